#include "core/infer/batch_prediction.h"

#include "core/io/blendshape_writer.h"
#include "core/io/file_error.h"
#include "core/io/format.h"
#include "core/model/recording.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <atomic>
#include <mutex>
#include <optional>

namespace aubs::infer {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::infer::BatchPrediction)
};

// Files per chunk: big enough for the batched GRU path to fill its tiles and threads, small
// enough that memory stays bounded (only the model's 17 input columns are kept per file).
constexpr size_t kChunk = 256;

}  // namespace

QString predictionFileName(const QString &openFaceFile)
{
    const QString name = QFileInfo(openFaceFile).fileName();
    const auto key = KeyPattern::paper().match(name);
    return QStringLiteral("_pred_%1.csv").arg(key ? key->text : QFileInfo(name).completeBaseName());
}

std::vector<BatchJob> planFolder(const QString &folder, const QString &outFolder, const std::function<bool(qsizetype)> &keep)
{
    const QStringList files = QDir(folder).entryList({QStringLiteral("*.csv")}, QDir::Files, QDir::Name);
    std::vector<BatchJob> jobs;
    for (qsizetype i = 0; i < files.size(); ++i)
        if (!keep || keep(i))
            jobs.push_back({QDir(folder).filePath(files[i]), QDir(outFolder).filePath(predictionFileName(files[i]))});
    return jobs;
}

BatchResult runBatch(const Model &model, const std::vector<BatchJob> &jobs, const PredictOptions &options,
                     const BatchProgress &progress)
{
    BatchResult result;
    std::mutex mutex;  // guards result's lists, done and the progress callback
    qsizetype done = 0;
    std::atomic<bool> cancelled{false};
    // Two steps per file (read, write) so progress moves during both.
    const qsizetype total = qsizetype(jobs.size()) * 2;
    auto step = [&](const QString &file, const QString &error) {
        const std::lock_guard lock(mutex);
        if (!error.isEmpty())
            result.errors << error;
        ++done;
        if (progress && !progress(done, total, file))
            cancelled = true;
    };

    for (size_t first = 0; first < jobs.size() && !cancelled; first += kChunk) {
        const size_t count = std::min(kChunk, jobs.size() - first);
        QElapsedTimer timer;
        timer.start();
        std::vector<std::optional<Track>> inputs(count);
        parallelFor(int(count), options.threads, [&](int i) {
            if (cancelled)
                return;
            const BatchJob &job = jobs[first + size_t(i)];
            QString error;
            try {
                const Track au = readTrack(job.input, Format::OpenFace);
                Track selected = au.selectChannels(model.info.inputChannels);  // a full file has ~700 columns
                prepareInput(model.info, selected, options.raw);  // too short, NaN: this file's error
                inputs[size_t(i)] = std::move(selected);
            } catch (const FileError &e) {
                error = e.toString();
            } catch (const std::invalid_argument &) {  // selectChannels: an input channel is absent
                error = FileError(job.input, Text::tr("lacks some of the model's inputs (%1)")
                                                 .arg(model.info.inputChannels.join(QLatin1Char(' ')))).toString();
            }
            step(QFileInfo(job.input).fileName(), error);
            if (!error.isEmpty())
                step(QFileInfo(job.input).fileName(), {});  // nothing to write: its second step is done
        });
        result.readSeconds += timer.restart() / 1000.0;

        std::vector<const Track *> batch;
        std::vector<size_t> where;
        for (size_t i = 0; i < count; ++i)
            if (inputs[i]) {
                batch.push_back(&*inputs[i]);
                where.push_back(first + i);
            }
        const std::vector<Track> predictions = predictTracks(model, batch, options);
        result.inferenceSeconds += timer.restart() / 1000.0;

        parallelFor(int(predictions.size()), options.threads, [&](int k) {
            const BatchJob &job = jobs[where[size_t(k)]];
            QString error;
            try {
                const QStringList warnings = writePaperCsv(predictions[size_t(k)], job.output);
                const std::lock_guard lock(mutex);
                for (const QString &w : warnings)
                    result.warnings << job.output + QLatin1String(": ") + w;
                ++result.written;
                result.frames += predictions[size_t(k)].sampleCount();
            } catch (const FileError &e) {
                error = e.toString();
            }
            step(QFileInfo(job.output).fileName(), error);
        });
        result.writeSeconds += timer.elapsed() / 1000.0;
    }
    result.cancelled = cancelled;
    return result;
}

}  // namespace aubs::infer
