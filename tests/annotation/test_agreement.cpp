// Agreement figures against tables worked out by hand (in the comments).

#include "core/annotation/agreement.h"
#include "core/io/file_error.h"
#include "core/annotation/facs.h"

#include <QJsonArray>
#include "annotation_test_support.h"

#include <QTest>
#include <cmath>

using namespace aubs::annotation;
using aubs::annotation::test::near;
using aubs::annotation::test::span;
using aubs::ChannelMatrix;
using aubs::Track;

namespace {

std::vector<uint8_t> mask(std::initializer_list<int> bits)
{
    std::vector<uint8_t> m;
    for (int b : bits)
        m.push_back(uint8_t(b));
    return m;
}

// 10 samples at 10 Hz; sample 9 lost tracking.
Track openFaceTrack()
{
    ChannelMatrix v = ChannelMatrix::Zero(10, 3);
    const float c12[] = {1, 1, 1, 0, 1, 0, 0, 0, 0, 1};
    const float r12[] = {3, 2, 0.5f, 1.5f, 0.2f, 0, 0, 0, 0, 4};
    for (int i = 0; i < 10; ++i) {
        v(i, 0) = c12[i];
        v(i, 1) = r12[i];
    }
    Track t({QStringLiteral("AU12_c"), QStringLiteral("AU12_r"), QStringLiteral("AU06_c")}, v,
            aubs::regularTimestamps(10, 10.0), 10.0, aubs::TrackKind::ActionUnits);
    t.setValid(9, false);
    return t;
}

}  // namespace

class TestAgreement : public QObject {
    Q_OBJECT
private slots:
    void kappaOfATextbookTable()
    {
        // a = 20 both, b = 5 only reference, c = 10 only other, d = 15 neither (n = 50):
        // p_o = 35/50 = 0.7, p_e = (25*30 + 25*20)/2500 = 0.5, kappa = 0.2/0.5 = 0.4.
        FrameAgreement f;
        f.bothPresent = 20;
        f.onlyReference = 5;
        f.onlyOther = 10;
        f.bothAbsent = 15;
        QVERIFY(near(f.kappa(), 0.4));
        QVERIFY(near(f.precision(), 20.0 / 30.0));
        QVERIFY(near(f.recall(), 0.8));
        QVERIFY(near(f.f1(), 40.0 / 55.0));
    }

    void countsFramesFromMasks()
    {
        // a = 3, b = 1, c = 1, d = 5: p_o = 0.8, p_e = (4*4 + 6*6)/100 = 0.52, kappa = 0.28/0.48.
        const FrameAgreement f = frameAgreement(mask({1, 1, 1, 1, 0, 0, 0, 0, 0, 0}), mask({1, 1, 1, 0, 1, 0, 0, 0, 0, 0}));
        QCOMPARE(f.bothPresent, 3);
        QCOMPARE(f.onlyReference, 1);
        QCOMPARE(f.onlyOther, 1);
        QCOMPARE(f.bothAbsent, 5);
        QVERIFY(near(f.kappa(), 0.28 / 0.48));
        QVERIFY(near(f.f1(), 0.75));
        // Nobody ever present: chance agreement is 1 and kappa undefined, not 1 or 0.
        const FrameAgreement none = frameAgreement(mask({0, 0, 0}), mask({0, 0, 0}));
        QVERIFY(std::isnan(none.kappa()));
        QVERIFY(std::isnan(none.precision()));
        QVERIFY(std::isnan(none.f1()));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, frameAgreement(mask({0}), mask({0, 1})));
    }

    void matchesEventsByGreatestOverlap()
    {
        // r0 [1,2] overlaps o0 by 0.9; r1 [5,6] overlaps o1 by 0.5 and o2 by 0.4: o1 wins.
        const EventAgreement e = eventAgreement({{1, 2}, {5, 6}}, {{1.1, 2.2}, {4.8, 5.5}, {5.6, 6.1}});
        QCOMPARE(e.referenceEvents, 2);
        QCOMPARE(e.otherEvents, 3);
        QCOMPARE(e.matched, 2);
        QVERIFY(near(e.meanAbsOnsetError, (0.1 + 0.2) / 2));
        QVERIFY(near(e.meanAbsOffsetError, (0.2 + 0.5) / 2));
        QVERIFY(near(e.meanOnsetError, (0.1 - 0.2) / 2));
        QVERIFY(near(e.meanOffsetError, (0.2 - 0.5) / 2));
        QVERIFY(std::isnan(eventAgreement({{0, 1}}, {{2, 3}}).meanAbsOnsetError));
    }

    void agreesWithOpenFacePresence()
    {
        Tier coding = facs::tier(QStringLiteral("coder"));
        coding.insert(span(0.0, 0.4, QStringLiteral("AU12")));  // samples 0-3
        const AgreementReport r = agreeWithOpenFace(coding, openFaceTrack());
        QCOMPARE(r.frames, 9);
        QCOMPARE(r.excludedFrames, 1);
        QCOMPARE(r.labels.size(), size_t(2));  // AU6, AU12: the _c channels the track has
        const LabelAgreement &au12 = r.labels[1];
        QCOMPARE(au12.label, QStringLiteral("AU12"));
        // a = 3 (0,1,2), b = 1 (3), c = 1 (4), d = 4 (5-8); n = 9:
        // p_o = 7/9, p_e = (4*4 + 5*5)/81 = 41/81, kappa = (63 - 41)/(81 - 41) = 22/40.
        QCOMPARE(au12.frames.bothPresent, 3);
        QCOMPARE(au12.frames.onlyReference, 1);
        QCOMPARE(au12.frames.onlyOther, 1);
        QCOMPARE(au12.frames.bothAbsent, 4);
        QVERIFY(near(au12.frames.kappa(), 22.0 / 40.0));
        // OpenFace events [0, 0.3) and [0.4, 0.5); the coded [0, 0.4) matches the first.
        QCOMPARE(au12.events.otherEvents, 2);
        QCOMPARE(au12.events.matched, 1);
        QVERIFY(near(au12.events.meanOnsetError, 0.0));
        QVERIFY(near(au12.events.meanOffsetError, -0.1));
        QVERIFY(std::isnan(r.labels[0].frames.kappa()));  // AU6: nobody saw it
        const QJsonObject json = r.toJson();
        QCOMPARE(json.value("labels").toArray()[1].toObject().value("name").toString(), QStringLiteral("Lip Corner Puller"));
        QVERIFY(json.value("labels").toArray()[0].toObject().value("kappa").isNull());
    }

    void agreesWithThresholdedIntensity()
    {
        Tier coding = facs::tier(QStringLiteral("coder"));
        coding.insert(span(0.0, 0.4, QStringLiteral("12C")));  // FACS notation counts as AU 12
        OpenFaceAgreementOptions o;
        o.intensityThreshold = 1.0;  // present at samples 0, 1, 3 (3, 2, 1.5)
        const AgreementReport r = agreeWithOpenFace(coding, openFaceTrack(), o);
        QCOMPARE(r.labels.size(), size_t(1));  // only AU12 has _r
        // a = 3, b = 1 (2), c = 0, d = 5: p_o = 8/9, p_e = (4*3 + 5*6)/81 = 42/81, kappa = 30/39.
        QVERIFY(near(r.labels[0].frames.kappa(), 30.0 / 39.0));
        QVERIFY(near(r.labels[0].frames.precision(), 1.0));
    }

    void agreesBetweenCoders()
    {
        Tier a(QStringLiteral("A")), b(QStringLiteral("B"));
        a.insert(span(0.0, 0.4, QStringLiteral("AU12")));
        a.insert(span(0.5, 1.0, QStringLiteral("speech")));
        b.insert(span(0.1, 0.4, QStringLiteral("12")));
        b.insert(span(0.5, 0.8, QStringLiteral("speech")));
        const AgreementReport r = agreeBetweenCoders(a, b, 10.0);
        QCOMPARE(r.frames, 10);  // centres 0.05 ... 0.95
        QCOMPARE(r.labels.size(), size_t(2));
        QCOMPARE(r.labels[0].label, QStringLiteral("AU12"));
        // AU12: A frames 0-3, B frames 1-3: a = 3, b = 1, c = 0, d = 6;
        // p_o = 0.9, p_e = (4*3 + 6*7)/100 = 0.54, kappa = 0.36/0.46.
        QVERIFY(near(r.labels[0].frames.kappa(), 0.36 / 0.46));
        QVERIFY(near(r.labels[0].events.meanOnsetError, 0.1));
        // speech: A 5-9, B 5-7: a = 3, b = 2, c = 0, d = 5; p_o = 0.8, p_e = 0.5, kappa = 0.6.
        QCOMPARE(r.labels[1].label, QStringLiteral("speech"));
        QVERIFY(near(r.labels[1].frames.kappa(), 0.6));
        QVERIFY(near(r.labels[1].events.meanOffsetError, -0.2));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, agreeBetweenCoders(a, b, 0));

        // The JSON `aubs agree --json` prints reads back to the same figures (reports use it).
        const AgreementReport back = agreementFromJson(r.toJson(), QStringLiteral("agree.json"));
        QCOMPARE(back.frames, r.frames);
        QCOMPARE(back.labels.size(), r.labels.size());
        QVERIFY(near(back.labels[0].frames.kappa(), 0.36 / 0.46));
        QVERIFY(near(back.labels[1].events.meanOffsetError, -0.2));
        QCOMPARE(back.labels[1].events.matched, r.labels[1].events.matched);
        QVERIFY_THROWS_EXCEPTION(aubs::FileError, agreementFromJson(QJsonObject{{"x", 1}}, QStringLiteral("bad.json")));
    }

    void refusesATrackWithoutAus()
    {
        Track t({QStringLiteral("jawOpen")}, ChannelMatrix::Zero(3, 1), aubs::regularTimestamps(3, 60), 60);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, agreeWithOpenFace(Tier(QStringLiteral("x")), t));
    }
};

QTEST_GUILESS_MAIN(TestAgreement)
#include "test_agreement.moc"
