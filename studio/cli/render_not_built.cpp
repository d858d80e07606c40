// `aubs render` in the headless build (AUBS_BUILD_GUI=OFF): VTK, MPI and X11 are not linked, so
// the command exists only to say so, with the usage exit code, instead of being an unknown name.
// studio/cli/CMakeLists.txt compiles this file in place of cmd_render.cpp.

#include "cli_support.h"

#include <QCoreApplication>

namespace aubs::cli {
namespace {

struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::cli::render)
};

int run(const QStringList &)
{
    // main prints "aubs render: <message>" and exits 2 (bad usage: this build cannot do it).
    throw UsageError(Text::tr("not built in: this aubs was built without VTK (AUBS_BUILD_GUI=OFF); "
                              "use a build with the studio to render avatars"));
}

CommandRegistration reg("render", QT_TRANSLATE_NOOP("aubs::cli::Commands", "render the avatar offscreen (not built in: headless build)"), &run);

}  // namespace
}  // namespace aubs::cli
