#include "generated_files.h"

#include "npy_fixture.h"

#include "core/io/timecode.h"
#include "core/model/vocabulary.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtEndian>
#include <charconv>
#include <cstring>

namespace aubs::bench {

namespace {

float weight(std::mt19937 &rng)
{
    std::uniform_real_distribution<float> u(0.f, 1.f);
    return u(rng) < 0.35f ? 0.f : u(rng) * u(rng) * 0.6f;
}

void appendShortest(QByteArray &out, float v)
{
    if (v == 0.f) {
        out += "0.0";
        return;
    }
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, end - buf);
}

void appendFixed(QByteArray &out, double v, int decimals)
{
    char buf[64];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    out.append(buf, end - buf);
}

QByteArray liveLinkHeader()
{
    QByteArray h;
    for (const QString &n : vocab::arkitLiveLinkOrder() + vocab::rotationChannels())
        h += ',' + vocab::liveLinkName(n).toUtf8();
    return h;
}

}  // namespace

QByteArray paperCsv(int rows, std::mt19937 &rng, bool crlf)
{
    const char *eol = crlf ? "\r\n" : "\n";
    QByteArray out = liveLinkHeader().mid(1);
    out.truncate(out.indexOf(",HeadYaw"));
    out += eol;
    out.reserve(rows * 480);
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < 52; ++c) {
            if (c)
                out += ',';
            appendShortest(out, weight(rng));
        }
        out += eol;
    }
    return out;
}

QByteArray liveLinkFaceCsv(int rows, std::mt19937 &rng)
{
    QByteArray out = "Timecode,BlendShapeCount" + liveLinkHeader() + '\n';
    out.reserve(rows * 700);
    for (int r = 0; r < rows; ++r) {
        out += formatTimecode(3600.0 + r / 60.0, 60).toLatin1() + ",61";
        for (int c = 0; c < 61; ++c) {
            out += ',';
            appendFixed(out, weight(rng), 10);
        }
        out += '\n';
    }
    return out;
}

QByteArray openFaceCsv(int rows, std::mt19937 &rng)
{
    QByteArray out = "frame, face_id, timestamp, confidence, success, gaze_0_x, gaze_0_y, gaze_0_z, gaze_1_x, gaze_1_y, "
                     "gaze_1_z, gaze_angle_x, gaze_angle_y, pose_Tx, pose_Ty, pose_Tz, pose_Rx, pose_Ry, pose_Rz";
    for (const QString &au : vocab::openFaceIntensityAus())
        out += ", " + au.toUtf8();
    for (const QString &au : vocab::openFacePresenceAus())
        out += ", " + au.toUtf8();
    out += '\n';
    std::normal_distribution<double> n(0, 1);
    for (int r = 0; r < rows; ++r) {
        out += QByteArray::number(r + 1) + ", 0, ";
        appendFixed(out, r / 58.0, 3);
        out += ", 0.98, 1";
        for (int c = 0; c < 8; ++c) {
            out += ", ";
            appendFixed(out, n(rng) * 0.2, 6);
        }
        for (int c = 0; c < 6; ++c) {
            out += ", ";
            appendFixed(out, n(rng) * (c < 3 ? 100 : 0.2), c < 3 ? 1 : 3);
        }
        for (int c = 0; c < 17; ++c) {
            out += ", ";
            appendFixed(out, weight(rng) * 5, 2);
        }
        for (int c = 0; c < 18; ++c)
            out += rng() % 3 ? ", 0.0" : ", 1.0";
        out += '\n';
    }
    return out;
}

QByteArray mediaPipeCsv(int rows, std::mt19937 &rng)
{
    QByteArray out = "timestamp_ms,_neutral";
    for (const QString &n : vocab::arkitAlphabeticalOrder())
        if (n != QLatin1String("tongueOut"))
            out += ',' + n.toUtf8();
    out += '\n';
    for (int r = 0; r < rows; ++r) {
        out += QByteArray::number(r * 33) + ",1.2345678e-06";
        for (int c = 0; c < 51; ++c)
            out += ',' + QByteArray::number(weight(rng), 'g', 8);
        out += '\n';
    }
    return out;
}

QByteArray emoTalkNpy(int rows, std::mt19937 &rng)
{
    QByteArray data;
    data.reserve(qsizetype(rows) * 52 * 4);
    for (int i = 0; i < rows * 52; ++i) {
        const float v = qToLittleEndian(weight(rng));
        data.append(reinterpret_cast<const char *>(&v), 4);
    }
    return test::npyBytes("<f4", false, "(" + QByteArray::number(rows) + ", 52)", data);
}

QByteArray mediaPipeJson(int rows, std::mt19937 &rng)
{
    QJsonArray frames;
    for (int r = 0; r < rows; ++r) {
        QJsonArray cats{QJsonObject{{QStringLiteral("category_name"), QStringLiteral("_neutral")}, {QStringLiteral("score"), 0.0}}};
        for (const QString &n : vocab::arkitAlphabeticalOrder())
            if (n != QLatin1String("tongueOut"))
                cats.append(QJsonObject{{QStringLiteral("category_name"), n}, {QStringLiteral("score"), double(weight(rng))}});
        frames.append(QJsonObject{{QStringLiteral("timestamp_ms"), r * 33}, {QStringLiteral("blendshapes"), cats}});
    }
    return QJsonDocument(frames).toJson(QJsonDocument::Compact);
}

QByteArray audio2FaceJson(int rows, std::mt19937 &rng)
{
    QJsonArray weights;
    for (int r = 0; r < rows; ++r) {
        QJsonArray row;
        for (int c = 0; c < 52; ++c)
            row.append(double(weight(rng)));
        weights.append(row);
    }
    return QJsonDocument(QJsonObject{{QStringLiteral("exportFps"), 30},
                                     {QStringLiteral("numPoses"), 52},
                                     {QStringLiteral("numFrames"), rows},
                                     {QStringLiteral("facsNames"), QJsonArray::fromStringList(vocab::arkitAppleOrder())},
                                     {QStringLiteral("weightMat"), weights}})
        .toJson(QJsonDocument::Compact);
}

}  // namespace aubs::bench
