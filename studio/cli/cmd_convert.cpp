// aubs convert: reads any blend-shape track and writes it as a Live Link Face CSV or in the
// paper's 52-column layout.

#include "cli_support.h"

#include "core/io/atomic_write.h"
#include "core/io/blendshape_writer.h"
#include "core/io/format.h"

#include <QCoreApplication>

namespace {

using namespace aubs;

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::cli::convert)
};

int run(const QStringList &args)
{
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("in"), Text::tr("Blend-shape track to read (any readable format)."), QStringLiteral("IN"));
    parser.addPositionalArgument(QStringLiteral("out"), Text::tr("CSV file to write (replaced atomically)."), QStringLiteral("OUT"));
    parser.addOption({QStringLiteral("format"),
                      Text::tr("Output layout: livelinkface (Timecode, BlendShapeCount, 61 channels; the default) or plain "
                         "(the paper's 52 PascalCase columns, no time)."),
                      QStringLiteral("layout"), QStringLiteral("livelinkface")});
    parser.addOption({QStringLiteral("input-format"), Text::tr("Read IN as this format instead of detecting it."), QStringLiteral("id")});
    parser.addOption({QStringLiteral("rate"), Text::tr("Nominal rate of IN in Hz, for inputs without one."), QStringLiteral("hz")});
    cli::parseOrExit(parser, QStringLiteral("convert"),
                     Text::tr("Converts a blend-shape track (Live Link Face, plain CSV, EmoTalk .npy, MediaPipe, Audio2Face)\n"
                        "to a Live Link Face CSV or to the paper's 52-column CSV. Channels the input lacks are\n"
                        "written as 0 and reported on stderr."),
                     args);
    const QStringList pos = parser.positionalArguments();
    if (pos.size() != 2)
        throw cli::UsageError(Text::tr("expected IN and OUT (see --help)"));
    const QString layout = parser.value(QStringLiteral("format"));
    if (layout != QLatin1String("livelinkface") && layout != QLatin1String("plain"))
        throw cli::UsageError(Text::tr("--format is livelinkface or plain, got '%1'").arg(layout));
    refuseOutputOntoInputs(pos[1], {pos[0]});
    ReadOptions options;
    options.rateOverrideHz = cli::numberOption(parser, QStringLiteral("rate"), cli::kRateRange, 0);
    Format in = Format::Unknown;
    if (parser.isSet(QStringLiteral("input-format"))) {
        const auto f = formatFromId(parser.value(QStringLiteral("input-format")));
        if (!f || !isTrackFormat(*f))
            throw cli::UsageError(Text::tr("unknown track --input-format '%1'").arg(parser.value(QStringLiteral("input-format"))));
        in = *f;
    }
    const Track track = readTrack(pos[0], in, options);
    if (track.kind() != TrackKind::BlendShapes)
        throw cli::UsageError(Text::tr("%1 is a %2 track, not blend shapes: only blend-shape tracks can be converted")
                                  .arg(pos[0], track.source().format));
    const QStringList warnings = layout == QLatin1String("plain") ? writePaperCsv(track, pos[1]) : writeLiveLinkFaceCsv(track, pos[1]);
    for (const QString &w : warnings)
        cli::printError(QStringLiteral("aubs convert: %1: %2").arg(pos[1], w));
    return cli::kExitOk;
}

aubs::cli::CommandRegistration reg("convert", QT_TRANSLATE_NOOP("aubs::cli::Commands", "write a blend-shape track as Live Link Face or the paper's CSV"), &run);

}  // namespace
