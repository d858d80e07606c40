// The annotation panel on a real Session: drag to create, drag an edge (snapped to frames),
// code by keyboard while the clock runs, undo through the session's stack, the project JSON
// kept in step, the list's search, and drawing only what is visible with thousands.

#include "core/annotation/annotation_json.h"
#include "core/annotation/agreement.h"
#include "core/annotation/auto_annotate.h"
#include "core/annotation/eaf.h"
#include "core/annotation/facs.h"
#include "core/io/format.h"
#include "test_support.h"
#include "widgets/annotation/agreement_view.h"
#include "widgets/annotation/annotation_list.h"
#include "widgets/annotation/annotation_panel.h"
#include "widgets/annotation/annotation_tracks_view.h"
#include "widgets/annotation/session_annotations.h"
#include "widgets/annotation/vocabulary_editor.h"
#include "widgets/session/session.h"
#include "widgets/widget_fixtures.h"

#include <QComboBox>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using namespace aubs;
using namespace aubs::annotation;

namespace {

const Tier &tierNamed(AnnotationPanel &panel, const QString &name)
{
    return *panel.annotations().set().tier(name);
}

// A session with 10 s of 60 Hz ground truth (the frames edits snap to) and its panel, shown.
struct ShownPanel {
    Session session;
    std::unique_ptr<AnnotationPanel> panel;
    ShownPanel()
    {
        session.addTrack(test::syntheticBlendShapes("truth", TrackRole::GroundTruth, 600, 60.0));
        panel = std::make_unique<AnnotationPanel>(session);
        panel->resize(1200, 500);
        panel->show();
    }
};

}  // namespace

class TestAnnotationPanel : public QObject {
    Q_OBJECT
private slots:
    // The agreement tab on the real OpenFace file: a FACS tier made from OpenFace's own AU
    // presence (imported from ELAN) agrees with it, the numbers are core's, and the table
    // follows an edit of the coding.
    void agreementTabComparesWithOpenFace()
    {
        Session session;
        RecordingTrack of;
        of.name = QStringLiteral("OpenFace");
        of.role = TrackRole::AuInput;
        of.track = std::make_shared<const Track>(readTrack(aubs::test::dataPath(QStringLiteral("real/openface/OpenFace_Test.csv"))));
        QVERIFY(session.addTrack(of) >= 0);
        AnnotationPanel panel(session);
        AgreementView *view = panel.agreement();
        view->computeNow();
        QCOMPARE(view->table()->rowCount(), 0);
        QVERIFY(view->summary().contains(QStringLiteral("coding tier")));

        AnnotationSet set;
        set.vocabularies.append(facs::vocabulary());  // as `aubs annotate auto` writes it
        set.addTier(openFacePresenceTier(*of.track));
        QTemporaryDir dir;
        const QString eaf = dir.filePath(QStringLiteral("auto.eaf"));
        writeEaf(set, eaf);
        QVERIFY(panel.importEaf(eaf));
        view->otherBox()->setCurrentIndex(0);  // OpenFace presence
        view->computeNow();
        // The imported tier (ELAN keeps milliseconds; this file's samples are 1 ms apart, so an
        // event edge may move by a sample) against OpenFace, as core computes it.
        const AgreementReport expected = agreeWithOpenFace(tierNamed(panel, QStringLiteral("OpenFace AUs")), *of.track);
        QCOMPARE(view->table()->rowCount(), int(expected.labels.size()));
        QVERIFY(view->summary().contains(QStringLiteral("%1 frames").arg(expected.frames)));
        int matched = 0;
        for (int row = 0; row < view->table()->rowCount(); ++row) {
            const QString f1 = view->table()->item(row, 4)->text();
            const auto &l = *std::find_if(expected.labels.begin(), expected.labels.end(),
                                          [&](const LabelAgreement &x) { return x.label == view->table()->item(row, 0)->text(); });
            QCOMPARE(f1, std::isfinite(l.frames.f1()) ? QString::number(l.frames.f1(), 'f', 3) : QStringLiteral("–"));
            matched += view->table()->item(row, 7)->text().toInt();
            if (l.events.matched > 0)
                QVERIFY(l.frames.f1() > 0.9);  // OpenFace's own events, coded back
        }
        QVERIFY(matched >= 2);  // AU5 and AU23 have events in this file

        // The background computation follows an edit: drop the coding, the table empties.
        QSignalSpy computed(view, &AgreementView::computed);
        QVERIFY(panel.annotations().apply(panel.annotations().document().removeTier(QStringLiteral("OpenFace AUs"))));
        QVERIFY(computed.wait(3000));
        QCOMPARE(view->table()->rowCount(), 0);
    }

    void dragCreatesAndEdgeDragSnapsToFrames()
    {
        ShownPanel shown;
        QVERIFY(QTest::qWaitForWindowExposed(shown.panel.get()));
        Session &session = shown.session;
        AnnotationPanel &panel = *shown.panel;
        QVERIFY(panel.addTier(QStringLiteral("speech"), false));
        AnnotationTracksView *view = panel.tracks();
        const int y = view->rowRect(0).center().y();
        const int steps = session.undoStack()->count();
        QTest::mousePress(view, Qt::LeftButton, {}, QPoint(int(view->xOf(2.0)), y));
        QTest::mouseMove(view, QPoint(int(view->xOf(3.0)), y));
        QTest::mouseMove(view, QPoint(int(view->xOf(4.0)), y));
        QTest::mouseRelease(view, Qt::LeftButton, {}, QPoint(int(view->xOf(4.0)), y));
        const Tier &t = tierNamed(panel, QStringLiteral("speech"));
        QCOMPARE(t.size(), 1);
        const Annotation a = t.annotations()[0];
        QVERIFY(std::abs(a.start - 2.0) < 0.02 && std::abs(a.end - 4.0) < 0.02);
        QCOMPARE(std::round(a.start * 60.0), a.start * 60.0);  // on a frame of the 60 fps track
        QCOMPARE(session.undoStack()->count(), steps + 1);
        // The project JSON has it, for the next save.
        QCOMPARE(fromJson(session.project().annotations, {}).tier("speech")->size(), 1);

        // Drag the end edge to 5 s.
        QTest::mousePress(view, Qt::LeftButton, {}, QPoint(int(std::round(view->xOf(a.end))), y));
        QTest::mouseMove(view, QPoint(int(view->xOf(5.0)), y));
        QTest::mouseRelease(view, Qt::LeftButton, {}, QPoint(int(view->xOf(5.0)), y));
        const Annotation moved = tierNamed(panel, QStringLiteral("speech")).annotations()[0];
        QCOMPARE(moved.start, a.start);
        QVERIFY2(std::abs(moved.end - 5.0) < 0.02, qPrintable(QString::number(moved.end)));
        QCOMPARE(std::round(moved.end * 60.0), moved.end * 60.0);

        // Undo twice through the session: back to no annotation, JSON too; redo brings them back.
        session.undoStack()->undo();
        QCOMPARE(tierNamed(panel, QStringLiteral("speech")).annotations()[0].end, a.end);
        session.undoStack()->undo();
        QTest::qWait(1);  // the deferred consistency check
        QCOMPARE(tierNamed(panel, QStringLiteral("speech")).size(), 0);
        QCOMPARE(fromJson(session.project().annotations, {}).tier("speech")->size(), 0);
        session.undoStack()->redo();
        session.undoStack()->redo();
        QTest::qWait(1);
        QCOMPARE(tierNamed(panel, QStringLiteral("speech")).annotations()[0].end, moved.end);
        QCOMPARE(panel.list()->visibleRows(), 1);
    }

    void codesByKeyboardWhileTheClockRuns()
    {
        ShownPanel shown;
        QVERIFY(QTest::qWaitForWindowExposed(shown.panel.get()));
        Session &session = shown.session;
        AnnotationPanel &panel = *shown.panel;
        QVERIFY(panel.addFacsTier(QStringLiteral("coder 1")));
        // Give AU12 the key 'k' and AU6 the key 'c' in the FACS vocabulary.
        ControlledVocabulary cv = *panel.annotations().set().vocabulary(QStringLiteral("FACS"));
        for (VocabularyEntry &e : cv.entries) {
            if (e.label == QLatin1String("AU12"))
                e.shortcut = QChar('k');
            if (e.label == QLatin1String("AU6"))
                e.shortcut = QChar('c');
        }
        QVERIFY(panel.annotations().apply(panel.annotations().document().setVocabulary(cv)));
        AnnotationTracksView *view = panel.tracks();
        view->setFocus();
        session.clock()->setTime(1.0);
        QTest::keyClick(view, Qt::Key_K);
        QVERIFY(view->hasOpenInterval());
        session.clock()->setTime(1.5);  // as if playing
        QTest::keyClick(view, Qt::Key_K);
        QTest::keyClick(view, Qt::Key_C);
        session.clock()->setTime(2.25);
        QTest::keyClick(view, Qt::Key_C);
        const Tier &t = tierNamed(panel, QStringLiteral("coder 1"));
        QCOMPARE(t.size(), 2);
        QCOMPARE(t.annotations()[0].label, QStringLiteral("AU12"));
        QCOMPARE(t.annotations()[0].start, 1.0);
        QCOMPARE(t.annotations()[0].end, 1.5);
        QCOMPARE(t.annotations()[1].label, QStringLiteral("AU6"));
        QCOMPARE(t.annotations()[1].end, 2.25);
        // The list finds by label; selecting and Delete removes.
        panel.list()->setFilter(QStringLiteral("au6"));
        QCOMPARE(panel.list()->visibleRows(), 1);
        view->select(0, t.annotations()[1].id);
        QTest::keyClick(view, Qt::Key_Delete);
        QCOMPARE(tierNamed(panel, QStringLiteral("coder 1")).size(), 1);
        QCOMPARE(panel.list()->visibleRows(), 0);
    }

    // "Vocabulary…" on a free tier: it starts from the labels the tier uses, refuses a table that
    // is not a vocabulary, binds the tier in one undo step, its keys code, and a label in use
    // cannot be dropped.
    void vocabularyEditorBindsTheTier()
    {
        ShownPanel shown;
        QVERIFY(QTest::qWaitForWindowExposed(shown.panel.get()));
        Session &session = shown.session;
        AnnotationPanel &panel = *shown.panel;
        const QString speech = QStringLiteral("speech");
        QVERIFY(panel.addTier(speech, false));
        QVERIFY(panel.annotations().apply(
            panel.annotations().document().addAnnotation(speech, {0, 1.0, 2.0, QStringLiteral("talk"), {}, {}, {}, {}})));
        const int before = session.undoStack()->index();

        VocabularyEditor *editor = panel.openVocabularyEditor();
        QVERIFY(editor);
        QTableWidget *table = editor->table();
        QCOMPARE(table->rowCount(), 1);
        QCOMPARE(table->item(0, VocabularyEditor::LabelColumn)->text(), QStringLiteral("talk"));
        editor->addEntry();
        const auto set = [table](int column, const char *text) { table->item(1, column)->setText(QLatin1String(text)); };
        QVERIFY(editor->problem().contains(QStringLiteral("no label")));
        set(VocabularyEditor::LabelColumn, "talk");
        QVERIFY(editor->problem().contains(QStringLiteral("twice")));
        set(VocabularyEditor::LabelColumn, "laugh");
        set(VocabularyEditor::KeyColumn, "-");
        QVERIFY(editor->problem().contains(QStringLiteral("letter or digit")));
        set(VocabularyEditor::KeyColumn, "l");
        set(VocabularyEditor::ColourColumn, "orange");
        QVERIFY(editor->problem().contains(QStringLiteral("#rrggbb")));
        set(VocabularyEditor::ColourColumn, "#FF8800");
        QVERIFY2(editor->problem().isEmpty(), qPrintable(editor->problem()));
        editor->accept();

        const auto vocabulary = [&]() { return panel.annotations().set().vocabularyOf(tierNamed(panel, speech)); };
        QVERIFY(vocabulary());
        QCOMPARE(vocabulary()->id, speech);
        QCOMPARE(vocabulary()->entries.size(), qsizetype(2));
        const VocabularyEntry laugh = vocabulary()->entries[1];
        QCOMPARE(laugh.label, QStringLiteral("laugh"));
        QCOMPARE(laugh.shortcut, QChar('l'));
        QCOMPARE(laugh.colour, QStringLiteral("#ff8800"));
        QVERIFY(!laugh.id.isEmpty() && laugh.id != vocabulary()->entries[0].id);
        QCOMPARE(session.undoStack()->index(), before + 1);  // vocabulary and binding: one step
        session.undoStack()->undo();
        QTest::qWait(1);
        QVERIFY(!vocabulary());
        QVERIFY(panel.annotations().set().vocabularies.isEmpty());
        session.undoStack()->redo();
        QTest::qWait(1);
        QVERIFY(vocabulary());

        // Its key codes with its label.
        AnnotationTracksView *view = panel.tracks();
        view->setFocus();
        session.clock()->setTime(3.0);
        QTest::keyClick(view, Qt::Key_L);
        session.clock()->setTime(3.5);
        QTest::keyClick(view, Qt::Key_L);
        QCOMPARE(tierNamed(panel, speech).size(), 2);
        QCOMPARE(tierNamed(panel, speech).annotations()[1].label, QStringLiteral("laugh"));

        // "talk" is in use: dropping it is refused and nothing changes.
        editor = panel.openVocabularyEditor();
        QVERIFY(editor);
        editor->table()->selectRow(0);
        editor->removeSelectedEntries();
        QCOMPARE(editor->table()->rowCount(), 1);
        const int steps = session.undoStack()->index();
        editor->accept();
        QCOMPARE(session.undoStack()->index(), steps);
        QCOMPARE(vocabulary()->entries.size(), qsizetype(2));
    }

    void importsAndExportsElan()
    {
        Session session;
        session.addTrack(test::syntheticBlendShapes("truth", TrackRole::GroundTruth, 600, 60.0));
        AnnotationPanel panel(session);
        QVERIFY(panel.importEaf(aubs::test::dataPath(QStringLiteral("annotation/elan_session.eaf"))));
        QCOMPARE(panel.annotations().set().tiers.size(), qsizetype(5));
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("back.eaf"));
        QVERIFY(panel.exportEaf(out));
        QVERIFY(readEaf(out) == readEaf(aubs::test::dataPath(QStringLiteral("annotation/elan_session.eaf"))));
        QVERIFY(panel.exportDelimited(dir.filePath(QStringLiteral("back.tsv"))));
        session.undoStack()->undo();  // the import was one step
        QTest::qWait(1);
        QCOMPARE(panel.annotations().set().tiers.size(), qsizetype(0));
        QVERIFY(!panel.importEaf(dir.filePath(QStringLiteral("missing.eaf"))));
    }

    // Four tiers of 5,000 annotations over a 10-minute take, all on screen at once. (Its speed is
    // not a test's business; a timing bound here failed under ASan on a busy machine.)
    void drawsTwentyThousandAnnotations()
    {
        Session session;
        session.addTrack(test::syntheticBlendShapes("truth", TrackRole::GroundTruth, 36000, 60.0));  // 10 min
        AnnotationPanel panel(session);
        panel.resize(1400, 600);
        AnnotationSet set;
        for (int k = 0; k < 4; ++k) {
            Tier t(QStringLiteral("tier %1").arg(k));
            for (int i = 0; i < 5000; ++i) {
                Annotation a;
                a.start = i * 0.12 + k * 0.01;
                a.end = a.start + 0.1;
                a.label = QStringLiteral("L%1").arg(i % 7);
                t.insert(a);
            }
            set.addTier(t);
        }
        QVERIFY(panel.annotations().apply(panel.annotations().document().replaceAll(set)));
        QCOMPARE(panel.list()->visibleRows(), 20000);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        // Every tier's row is covered with annotations along the take: boxes 1 px wide, one each
        // 0.12 s, in their labels' colours or their darker outlines.
        AnnotationTracksView *view = panel.tracks();
        const QImage image = view->grab().toImage();
        const AnnotationSet &shown = panel.annotations().set();
        for (int k = 0; k < 4; ++k) {
            QSet<QRgb> labelColours;
            for (int l = 0; l < 7; ++l) {
                const QColor c = AnnotationTracksView::colourFor(shown, shown.tiers[k], QStringLiteral("L%1").arg(l));
                labelColours << c.rgb() << c.darker(140).rgb();
            }
            const int y = view->rowRect(k).center().y();
            const int x0 = int(view->xOf(1.0)), x1 = int(view->xOf(590.0));
            int covered = 0;
            for (int x = x0; x < x1; ++x)
                covered += labelColours.contains(image.pixel(x, y));
            QVERIFY2(covered > (x1 - x0) * 9 / 10, qPrintable(QStringLiteral("tier %1: %2 of %3 px").arg(k).arg(covered).arg(x1 - x0)));
        }
    }
};

QTEST_MAIN(TestAnnotationPanel)
#include "test_annotation_panel.moc"
