// aubs infer: runs a model (the paper's GRU from a .pth, a .aubsmodel manifest, or the built-in
// FACS baseline) on OpenFace AU files and writes blend-shape predictions in the paper's layout.

#include "cli_support.h"

#include "core/infer/batch_prediction.h"
#include "core/io/atomic_write.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace {

using namespace aubs;

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::cli::infer)
};

// The jobs, each output checked against every input before anything is read: a prediction may
// go into the input folder, but never replace a file there.
std::vector<infer::BatchJob> plan(const QString &openface, const QString &out, const cli::Shard &shard)
{
    const QFileInfo in(openface);
    if (in.isFile()) {
        const QString output = QFileInfo(out).isDir() ? QDir(out).filePath(infer::predictionFileName(openface)) : out;
        refuseOutputOntoInputs(output, {openface});
        return {{openface, output}};
    }
    if (!in.isDir())
        throw cli::UsageError(Text::tr("--openface %1 is neither a file nor a folder").arg(openface));
    const std::vector<infer::BatchJob> jobs = infer::planFolder(openface, out, [&](qsizetype i) { return shard.contains(i); });
    for (const infer::BatchJob &job : jobs)
        refuseOutputOntoInputs(job.output, {openface});
    if (!QDir().mkpath(out))
        throw cli::UsageError(Text::tr("--out %1: cannot create the folder").arg(out));
    return jobs;
}

int run(const QStringList &args)
{
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("model"),
                      Text::tr("A .pth checkpoint of the paper's code, a .aubsmodel manifest, or 'baseline' (the built-in "
                         "FACS-to-ARKit mapping)."),
                      QStringLiteral("MODEL")});
    parser.addOption({QStringLiteral("openface"), Text::tr("An OpenFace CSV, or a folder of them."), QStringLiteral("FILE_OR_DIR")});
    parser.addOption({QStringLiteral("out"),
                      Text::tr("Output CSV for one input; for a folder, the folder receiving _pred_<key>.csv files."),
                      QStringLiteral("FILE_OR_DIR")});
    parser.addOption({QStringLiteral("raw"), Text::tr("Skip the model's moving average (the paper's models were trained with it).")});
    parser.addOption({QStringLiteral("architecture"),
                      Text::tr("For a .pth: GRUNetPack, GRUNet, GRUNetNeg or FCNet (default: from the file name, then the keys)."),
                      QStringLiteral("NAME")});
    cli::addBatchOptions(parser);
    cli::parseOrExit(parser, QStringLiteral("infer"),
                     Text::tr("Predicts ARKit blend shapes from OpenFace action units with the paper's GRU, another network "
                        "of its code, or the FACS baseline, writing the paper's 52-column CSVs."),
                     args);
    for (const char *required : {"model", "openface", "out"})
        if (!parser.isSet(QLatin1String(required)))
            throw cli::UsageError(Text::tr("--%1 is required").arg(QLatin1String(required)));

    const infer::PredictOptions options{parser.isSet(QStringLiteral("raw")), cli::jobsOption(parser)};
    const auto jobs = plan(parser.value(QStringLiteral("openface")), parser.value(QStringLiteral("out")),
                           cli::shardOption(parser));
    const infer::Model model =
        infer::loadModel(parser.value(QStringLiteral("model")), parser.value(QStringLiteral("architecture")));
    cli::printError(Text::tr("model: %1").arg(model.info.provenance()));

    const infer::BatchResult r = infer::runBatch(model, jobs, options, [](qsizetype done, qsizetype total, const QString &file) {
        cli::reportProgress(done, total, file);
        return true;
    });
    for (const QString &w : r.warnings)
        cli::printError(Text::tr("warning: %1").arg(w));
    for (const QString &e : r.errors)
        cli::printError(e);
    cli::printLine(Text::tr("%1 predictions (%2 frames) by %3; reading %4 s, inference %5 s, writing %6 s; %7 failed")
                       .arg(r.written)
                       .arg(r.frames)
                       .arg(model.info.name)
                       .arg(r.readSeconds, 0, 'f', 2)
                       .arg(r.inferenceSeconds, 0, 'f', 3)
                       .arg(r.writeSeconds, 0, 'f', 2)
                       .arg(r.errors.size()));
    return r.errors.isEmpty() ? cli::kExitOk : cli::kExitBadInput;
}

const cli::CommandRegistration reg("infer", QT_TRANSLATE_NOOP("aubs::cli::Commands", "predict blend shapes from OpenFace AUs (GRU checkpoint, manifest or baseline)"), &run);

}  // namespace
