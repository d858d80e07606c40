#pragma once
// A model the studio can run: a network plus what a checkpoint lacks (which channels go in, in
// which order and scale, how they are smoothed first, which channels come out, the rate it was
// trained at, where it came from). Three ways to get one, all through loadModel:
// - "baseline": the FACS-to-ARKit linear mapping built into the binary
//   (resources/models/facs_to_arkit_baseline.json, compiled in through baseline_model_json.h.in);
// - a .pth checkpoint of the paper's code, with the paper's metadata as defaults;
// - a .aubsmodel manifest (JSON, see docs/infer.md) that names its checkpoint and metadata,
//   or holds a linear map itself (the baseline's own format).

#include "core/infer/network.h"

#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

namespace aubs::infer {

enum class Preprocessing {
    MovingAverage,  // the paper's trailing moving average with mean fill (docs/infer.md, "Input")
    None,           // raw AU intensities (times the scale)
};

struct ModelInfo {
    QString name;          // shown in legends and the UI: "GRUNetPack (H=256)", "FACS baseline"
    QString architecture;  // Network::architecture()
    QString sourcePath;    // checkpoint or manifest; ":builtin:" for the embedded baseline
    QString description;
    QStringList sources;   // references (papers, cheat sheets) for documented models
    QStringList inputChannels;   // canonical AU names in network order
    float inputScale = 0.2f;     // multiplies every input: OpenFace intensities 0-5 -> 0-1
    Preprocessing preprocessing = Preprocessing::MovingAverage;
    int movingAverageWindow = 6;  // frames: int(100 ms * 60 / 1000) in the paper
    QStringList outputChannels;  // canonical names in network order
    double rateHz = 60.0;        // the rate the training data had

    // One line for notes and the UI: "GRUNetPack (H=256) from /x/y.pth".
    QString provenance() const;
};

struct Model {
    ModelInfo info;
    std::shared_ptr<const Network> network;
};

// The paper's architectures, for --architecture and manifests.
QStringList knownArchitectures();  // GRUNetPack GRUNet GRUNetNeg FCNet LinearMap

// "baseline", a .pth file or a .aubsmodel/.json manifest. architecture overrides the one
// inferred for a .pth (GRUNetNeg cannot be told from its keys; the file name
// "<Model>_<Loss>_<voice>.pth" of the paper's code is used when it starts with a known name).
// Throws FileError for unreadable or inconsistent files.
Model loadModel(const QString &spec, const QString &architecture = {});

// The FACS-to-ARKit baseline embedded in the binary (resources/models/facs_to_arkit_baseline.json).
Model baselineModel();

// A .pth state_dict with the paper's keys, and the paper's metadata.
Model modelFromCheckpoint(const QString &path, const QString &architecture = {});
// A manifest (.aubsmodel); relative weight paths are relative to the manifest's folder.
Model modelFromManifest(const QString &path);
// A manifest's JSON text; path names it in errors and anchors relative weight paths.
Model modelFromManifestJson(const QByteArray &json, const QString &path);

}  // namespace aubs::infer
