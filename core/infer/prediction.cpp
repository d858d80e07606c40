#include "core/infer/prediction.h"

#include "core/align/smoothing.h"
#include "core/io/file_error.h"

#include <QCoreApplication>
#include <cmath>
#include <stdexcept>

namespace aubs::infer {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::infer::Prediction)
};

QString trackName(const Track &t)
{
    return t.source().path.isEmpty() ? Text::tr("(AU track)") : t.source().path;
}

Track toTrack(const ModelInfo &info, const Track &au, const FrameMatrix &output, bool raw)
{
    Track out(info.outputChannels, output.transpose(), au.timestamps(), au.nominalRate(), TrackKind::BlendShapes);
    for (int i = 0; i < au.sampleCount(); ++i)
        out.setValid(i, au.isValid(i));  // a frame OpenFace lost gives a prediction from meaningless input
    SourceInfo source;
    source.format = QStringLiteral("prediction");
    const QString pre = info.preprocessing == Preprocessing::None || raw
                            ? Text::tr("raw intensities")
                            : Text::tr("%1-frame trailing moving average with mean fill").arg(info.movingAverageWindow);
    source.notes = Text::tr("predicted by %1 from %2; input: %3 AU intensities x %4, %5")
                       .arg(info.provenance(), trackName(au))
                       .arg(info.inputChannels.size())
                       .arg(double(info.inputScale))
                       .arg(pre);
    out.setSource(source);
    return out;
}

}  // namespace

FrameMatrix prepareInput(const ModelInfo &info, const Track &au, bool raw)
{
    const int frames = au.sampleCount();
    FrameMatrix input(info.inputChannels.size(), frames);
    std::vector<double> column(static_cast<size_t>(frames));
    for (int r = 0; r < info.inputChannels.size(); ++r) {
        const int c = au.channelIndex(info.inputChannels[r]);
        if (c < 0)
            throw FileError(trackName(au), Text::tr("the model needs channel %1, which the track lacks").arg(info.inputChannels[r]));
        const float *values = au.channelData(c);
        for (int i = 0; i < frames; ++i) {
            if (std::isnan(values[i]))
                throw FileError(trackName(au), Text::tr("%1 is missing at frame %2 (time %3 s): the model needs every value")
                                                   .arg(info.inputChannels[r]).arg(i + 1).arg(au.timeAt(i)));
            column[size_t(i)] = double(values[i]) * double(info.inputScale);
        }
        if (info.preprocessing == Preprocessing::MovingAverage && !raw && frames > 0) {
            if (frames < info.movingAverageWindow)
                throw FileError(trackName(au), Text::tr("%1 frames are fewer than the %2-frame moving average needs (use raw input)")
                                                   .arg(frames).arg(info.movingAverageWindow));
            column = align::trailingMovingAverageMeanFill(column, info.movingAverageWindow);
        }
        for (int i = 0; i < frames; ++i)
            input(r, i) = float(column[size_t(i)]);
    }
    return input;
}

std::vector<Track> predictTracks(const Model &model, const std::vector<const Track *> &aus, const PredictOptions &options)
{
    std::vector<FrameMatrix> inputs(aus.size());
    parallelFor(int(aus.size()), options.threads,
                [&](int i) { inputs[size_t(i)] = prepareInput(model.info, *aus[size_t(i)], options.raw); });
    std::vector<const FrameMatrix *> pointers;
    for (const FrameMatrix &m : inputs)
        pointers.push_back(&m);
    const std::vector<FrameMatrix> outputs = model.network->predict(pointers, options.threads);
    std::vector<Track> tracks;
    tracks.reserve(aus.size());
    for (size_t i = 0; i < aus.size(); ++i)
        tracks.push_back(toTrack(model.info, *aus[i], outputs[i], options.raw));
    return tracks;
}

Track predictTrack(const Model &model, const Track &au, const PredictOptions &options)
{
    return std::move(predictTracks(model, {&au}, options).front());
}

}  // namespace aubs::infer
