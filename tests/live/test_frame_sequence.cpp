// Loss, repeats, reordering and restarts counted from frame numbers.

#include "core/live/frame_sequence.h"

#include <QTest>

using aubs::live::FrameSequence;
using Arrival = FrameSequence::Arrival;

class TestFrameSequence : public QObject {
    Q_OBJECT
private slots:
    void countsLossRepeatsAndReordering()
    {
        FrameSequence s;
        QCOMPARE(s.add(100), Arrival::First);
        QCOMPARE(s.add(101), Arrival::InOrder);
        QCOMPARE(s.add(104), Arrival::InOrder);  // 102, 103 lost so far
        QCOMPARE(s.lost(), 2);
        QCOMPARE(s.add(102), Arrival::Reordered);  // late, not lost
        QCOMPARE(s.lost(), 1);
        QCOMPARE(s.add(104), Arrival::Repeat);
        QCOMPARE(s.add(102), Arrival::Repeat);
        QCOMPARE(s.add(105), Arrival::InOrder);
        QCOMPARE(s.unique(), 5);
        QCOMPARE(s.lost(), 1);
        QCOMPARE(s.repeats(), 2);
        QCOMPARE(s.reordered(), 1);
    }

    void thirtyOnSixtyStepsTwo()
    {
        FrameSequence s;
        for (int f = 0; f < 40; f += 2)
            s.add(f);
        QCOMPARE(s.step(), 2);
        QCOMPARE(s.lost(), 0);
        s.add(46);  // 40, 42, 44 lost
        QCOMPARE(s.lost(), 3);
    }

    void aJumpBackIsARestart()
    {
        FrameSequence s;
        s.add(5184000);  // 24:00:00 at 60 fps
        s.add(5184001);
        QCOMPARE(s.add(0), Arrival::Restart);  // past midnight
        QCOMPARE(s.add(1), Arrival::InOrder);
        QCOMPARE(s.restarts(), 1);
        QCOMPARE(s.lost(), 0);
    }

    void memoryIsBoundedByTheWindow()
    {
        FrameSequence s;
        for (int f = 0; f < 100000; ++f)
            s.add(f);
        QCOMPARE(s.add(99999 - FrameSequence::kWindow + 1), Arrival::Repeat);
        QCOMPARE(s.add(99999 - FrameSequence::kWindow - 10), Arrival::Reordered);  // out of the window
        QCOMPARE(s.lost(), 0);
    }
};

QTEST_GUILESS_MAIN(TestFrameSequence)
#include "test_frame_sequence.moc"
