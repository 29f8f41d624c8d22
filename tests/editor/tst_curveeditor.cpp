#include "model/commands/channeledits.h"
#include "model/document.h"
#include "views/curveeditordock.h"
#include "views/curveeditorwidget.h"
#include "views/timeaxis.h"
#include "views/timelinedock.h"
#include "views/timelinewidget.h"

#include <QAction>
#include <QApplication>
#include <QImage>
#include <QMenu>
#include <QTest>

using namespace nereid;

/// The timeline and the curve editor driven by QTest events on a small animated chain
/// (no OpenGL: runs on the offscreen platform). Every edit is checked to undo and redo exactly.
class TestCurveEditor : public QObject
{
    Q_OBJECT

private slots:
    void init();
    void cleanup();
    void paintedCurveLiesOnEvaluation();
    void insertKeyAtCursor();
    void ctrlClickInsertsOnCurve();
    void dragKeySnapsAndIsOneStep();
    void dragHandleAlignsAndIsOneStep();
    void deleteKeys();
    void interpolationMenu();
    void handleMenu();
    void cycleExtrapolation();
    void boxSelectCopyPaste();
    void lockedChannelIsNotEdited();
    void timelineScrubRetimeDelete();
    void playbackDropsFrames();

private:
    const Channel &theta2() const { return *findChannel(m_document->graph(), {1, Dof::Theta2}); }
    /// Checks that undo gives \a before and redo \a after, exactly.
    void checkUndoRedo(const Channel &before, const Channel &after);
    QPoint keyPos(int index, CurveEditorWidget::Part part = CurveEditorWidget::Part::Key) const;

    std::unique_ptr<Document> m_document;
    std::unique_ptr<TimeAxis> m_axis;
    std::unique_ptr<CurveEditorDock> m_dock;
    std::unique_ptr<TimelineDock> m_timeline;
    CurveEditorWidget *m_editor = nullptr;
};

void TestCurveEditor::init()
{
    std::vector<Ball> balls(3);
    balls[0].id = 0;
    balls[1].id = 1;
    balls[1].parents = {0};
    balls[1].radius = Channel(0.8);
    std::vector<Key> keys(3);
    keys[0].frame = 0, keys[0].value = -10;
    keys[1].frame = 24, keys[1].value = 10;
    keys[2].frame = 48, keys[2].value = -10;
    for (Key &k : keys)
        k.interp = Interpolation::Bezier;
    balls[1].theta2.setKeys(keys);
    balls[2].id = 2;
    balls[2].parents = {1};
    balls[2].radius = Channel(0.6);
    DocumentData data;
    data.graph = BallGraph(balls);
    m_document = std::make_unique<Document>(std::move(data));
    m_axis = std::make_unique<TimeAxis>();
    m_dock = std::make_unique<CurveEditorDock>(m_axis.get());
    m_dock->setDocument(m_document.get());
    m_document->setSelection({1});
    m_dock->setChannelVisible({1, Dof::Theta1}, false);
    m_dock->setChannelVisible({1, Dof::Radius}, false);
    m_editor = m_dock->editor();
    m_dock->resize(1000, 420);
    m_dock->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_dock.get()));
    m_editor->frameAll();
    QCOMPARE(m_editor->channels().size(), std::size_t(1));
    m_editor->setFocus();
}

void TestCurveEditor::cleanup()
{
    m_timeline.reset();
    m_dock.reset();
    m_axis.reset();
    m_document.reset();
}

void TestCurveEditor::checkUndoRedo(const Channel &before, const Channel &after)
{
    QVERIFY(!(before == after));
    QCOMPARE(theta2(), after);
    m_document->undoStack()->undo();
    QCOMPARE(theta2(), before);
    m_document->undoStack()->redo();
    QCOMPARE(theta2(), after);
}

QPoint TestCurveEditor::keyPos(int index, CurveEditorWidget::Part part) const
{
    return m_editor->pointOf({{1, Dof::Theta2}, index, part}).toPoint();
}

void TestCurveEditor::paintedCurveLiesOnEvaluation()
{
    const QImage image = m_editor->grab().toImage();
    const QColor color = m_editor->colorOf({1, Dof::Theta2});
    const auto close = [&](QColor c) {
        return std::abs(c.red() - color.red()) + std::abs(c.green() - color.green())
                   + std::abs(c.blue() - color.blue())
               < 40;
    };
    int checked = 0;
    int exact = 0;
    const qreal dpr = image.devicePixelRatio();
    for (int x = 5; x < m_editor->width() - 5; x += 3) {
        const double expected = m_editor->y(theta2().evaluate(m_axis->frameAt(x, m_editor)));
        if (expected < 8 || expected > m_editor->height() - 30)
            continue;
        // Stay off the keys' squares.
        bool nearKey = false;
        for (int i = 0; i < 3; ++i)
            nearKey = nearKey || std::abs(keyPos(i).x() - x) < 8;
        if (nearKey)
            continue;
        ++checked;
        bool found = false;
        for (int dy = -2; dy <= 2 && !found; ++dy)
            found = close(image.pixelColor(int(x * dpr), int((expected + dy) * dpr)));
        exact += found;
    }
    QVERIFY(checked > 200);
    QCOMPARE(exact, checked);
    // And the reverse: every pixel of the curve's colour lies on the evaluated curve.
    int strays = 0;
    for (int py = 0; py < image.height(); ++py)
        for (int px = int(5 * dpr); px < image.width() - int(5 * dpr); ++px)
            if (image.pixelColor(px, py) == color) {
                const double x = px / dpr;
                double lo = 1e9, hi = -1e9;
                for (double sx = x - 1.5; sx <= x + 1.5; sx += 0.5) {
                    const double e = m_editor->y(theta2().evaluate(m_axis->frameAt(sx, m_editor)));
                    lo = std::min(lo, e);
                    hi = std::max(hi, e);
                }
                if (py / dpr < lo - 2.5 || py / dpr > hi + 2.5)
                    ++strays;
            }
    QCOMPARE(strays, 0);
}

void TestCurveEditor::insertKeyAtCursor()
{
    const Channel before = theta2();
    m_document->setFrame(12);
    QTest::keyClick(m_editor, Qt::Key_I);
    const Channel after = theta2();
    QCOMPARE(after.keys().size(), std::size_t(4));
    const int index = after.keyIndexAt(12);
    QVERIFY(index >= 0);
    QCOMPARE(after.keys()[index].handles, HandleType::AutoClamped);
    QVERIFY(std::abs(after.keys()[index].value - before.evaluate(12)) < 1e-9);
    QCOMPARE(m_document->undoStack()->count(), 1);
    checkUndoRedo(before, after);
}

void TestCurveEditor::ctrlClickInsertsOnCurve()
{
    const Channel before = theta2();
    const double x = m_axis->x(30.3, m_editor);
    const QPoint pos(qRound(x),
                     qRound(m_editor->y(before.evaluate(m_axis->frameAt(qRound(x), m_editor)))));
    QTest::mouseClick(m_editor, Qt::LeftButton, Qt::ControlModifier, pos);
    const Channel after = theta2();
    QCOMPARE(after.keys().size(), std::size_t(4));
    QVERIFY(after.keyIndexAt(30) >= 0); // snapped to a whole frame
    checkUndoRedo(before, after);
}

void TestCurveEditor::dragKeySnapsAndIsOneStep()
{
    const Channel before = theta2();
    const QPoint start = keyPos(1);
    QTest::mousePress(m_editor, Qt::LeftButton, Qt::NoModifier, start);
    for (int i = 1; i <= 5; ++i)
        QTest::mouseMove(m_editor, start + QPoint(7 * i, -9 * i));
    QTest::mouseRelease(m_editor, Qt::LeftButton, Qt::NoModifier, start + QPoint(35, -45));
    const Channel after = theta2();
    const Key &moved = after.keys()[1];
    QCOMPARE(moved.frame, std::round(moved.frame));
    QVERIFY(moved.frame > 24);
    const double expectedValue
        = 10 + m_editor->valueAt(start.y() - 45) - m_editor->valueAt(start.y());
    QVERIFY(std::abs(moved.value - expectedValue) < 1e-6);
    QCOMPARE(m_document->undoStack()->count(), 1);
    checkUndoRedo(before, after);
    // A key cannot pass its neighbour.
    const QPoint again = keyPos(1);
    QTest::mousePress(m_editor, Qt::LeftButton, Qt::NoModifier, again);
    QTest::mouseMove(m_editor, again + QPoint(600, 0));
    QTest::mouseRelease(m_editor, Qt::LeftButton, Qt::NoModifier, again + QPoint(600, 0));
    QCOMPARE(theta2().keys()[1].frame, 47.0);
}

void TestCurveEditor::dragHandleAlignsAndIsOneStep()
{
    const Channel before = theta2();
    QTest::mouseClick(m_editor, Qt::LeftButton, Qt::NoModifier, keyPos(1)); // shows its handles
    const QPoint handle = keyPos(1, CurveEditorWidget::Part::RightHandle);
    QTest::mousePress(m_editor, Qt::LeftButton, Qt::NoModifier, handle);
    QTest::mouseMove(m_editor, handle + QPoint(10, -20));
    QTest::mouseMove(m_editor, handle + QPoint(20, -40));
    QTest::mouseRelease(m_editor, Qt::LeftButton, Qt::NoModifier, handle + QPoint(20, -40));
    const Channel after = theta2();
    const Key &key = after.keys()[1];
    QCOMPARE(key.handles, HandleType::Aligned);
    QVERIFY(key.right.y() > 0.1);
    // Aligned: the left handle is on the same line, pointing the other way.
    const double cross = key.left.x() * key.right.y() - key.left.y() * key.right.x();
    QVERIFY(std::abs(cross) < 1e-9 * key.left.norm() * key.right.norm() + 1e-12);
    QVERIFY(key.left.dot(key.right) < 0);
    QCOMPARE(m_document->undoStack()->count(), 1);
    checkUndoRedo(before, after);
    // The evaluation follows the new handle: the curve rises after the key.
    QVERIFY(after.evaluate(26) > before.evaluate(26));
}

void TestCurveEditor::deleteKeys()
{
    const Channel before = theta2();
    QTest::mouseClick(m_editor, Qt::LeftButton, Qt::NoModifier, keyPos(1));
    QTest::keyClick(m_editor, Qt::Key_X);
    const Channel afterX = theta2();
    QCOMPARE(afterX.keys().size(), std::size_t(2));
    checkUndoRedo(before, afterX);
    QTest::mouseClick(m_editor, Qt::LeftButton, Qt::NoModifier, keyPos(0));
    QTest::keyClick(m_editor, Qt::Key_Delete);
    QCOMPARE(theta2().keys().size(), std::size_t(1));
    checkUndoRedo(afterX, theta2());
}

void TestCurveEditor::interpolationMenu()
{
    const Channel before = theta2();
    QTest::mouseClick(m_editor, Qt::LeftButton, Qt::NoModifier, keyPos(0));
    QTest::keyClick(m_editor, Qt::Key_T);
    auto *menu = m_editor->findChild<QMenu *>(QStringLiteral("interpolationMenu"));
    QVERIFY(menu);
    QCOMPARE(menu->actions().size(), 4);
    for (QAction *a : menu->actions())
        if (a->text() == QStringLiteral("linear"))
            a->trigger();
    menu->close();
    const Channel after = theta2();
    QCOMPARE(after.keys()[0].interp, Interpolation::Linear);
    QCOMPARE(after.keys()[1].interp, Interpolation::Bezier);
    QVERIFY(std::abs(after.evaluate(6) - (-10 + 20 * 6 / 24.0)) < 1e-9);
    checkUndoRedo(before, after);
}

void TestCurveEditor::handleMenu()
{
    const Channel before = theta2();
    QTest::mouseClick(m_editor, Qt::LeftButton, Qt::NoModifier, keyPos(1));
    QTest::keyClick(m_editor, Qt::Key_V);
    auto *menu = m_editor->findChild<QMenu *>(QStringLiteral("handleMenu"));
    QVERIFY(menu);
    QCOMPARE(menu->actions().size(), 5);
    for (QAction *a : menu->actions())
        if (a->text() == QStringLiteral("vector"))
            a->trigger();
    menu->close();
    const Channel after = theta2();
    QCOMPARE(after.keys()[1].handles, HandleType::Vector);
    QVERIFY(std::abs(after.keys()[1].right.x() - 8) < 1e-9); // a third of the way to frame 48
    checkUndoRedo(before, after);
}

void TestCurveEditor::cycleExtrapolation()
{
    const Channel before = theta2();
    QTest::keyClick(m_editor, Qt::Key_E, Qt::ShiftModifier);
    QCOMPARE(theta2().extrapolation(), Extrapolation::Cycle);
    QVERIFY(std::abs(theta2().evaluate(60) - before.evaluate(12)) < 1e-9);
    checkUndoRedo(before, theta2());
}

void TestCurveEditor::boxSelectCopyPaste()
{
    const Channel before = theta2();
    // A box around the first two keys.
    const QPoint a = keyPos(0) + QPoint(-10, 0);
    const QPoint b = keyPos(1) + QPoint(10, 0);
    const QPoint topLeft(std::min(a.x(), b.x()), 2);
    const QPoint bottomRight(std::max(a.x(), b.x()), m_editor->height() - 2);
    QTest::mousePress(m_editor, Qt::LeftButton, Qt::NoModifier, topLeft);
    QTest::mouseMove(m_editor, bottomRight);
    QTest::mouseRelease(m_editor, Qt::LeftButton, Qt::NoModifier, bottomRight);
    QCOMPARE(m_editor->selection().size(), std::size_t(2));
    QTest::keyClick(m_editor, Qt::Key_C, Qt::ControlModifier);
    m_document->setFrame(60);
    QTest::keyClick(m_editor, Qt::Key_V, Qt::ControlModifier);
    const Channel after = theta2();
    QCOMPARE(after.keys().size(), std::size_t(5));
    QCOMPARE(after.keys()[3].frame, 60.0);
    QCOMPARE(after.keys()[3].value, -10.0);
    QCOMPARE(after.keys()[4].frame, 84.0);
    QCOMPARE(after.keys()[4].value, 10.0);
    checkUndoRedo(before, after);
}

void TestCurveEditor::lockedChannelIsNotEdited()
{
    m_dock->setChannelLocked({1, Dof::Theta2}, true);
    const Channel before = theta2();
    m_document->setFrame(12);
    QTest::keyClick(m_editor, Qt::Key_I);
    const QPoint start = keyPos(1);
    QTest::mousePress(m_editor, Qt::LeftButton, Qt::NoModifier, start);
    QTest::mouseMove(m_editor, start + QPoint(30, 30));
    QTest::mouseRelease(m_editor, Qt::LeftButton, Qt::NoModifier, start + QPoint(30, 30));
    QCOMPARE(theta2(), before);
    QCOMPARE(m_document->undoStack()->count(), 0);
}

void TestCurveEditor::timelineScrubRetimeDelete()
{
    m_timeline = std::make_unique<TimelineDock>(m_axis.get());
    m_timeline->setDocument(m_document.get());
    m_timeline->resize(1000, 100);
    m_timeline->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_timeline.get()));
    TimelineWidget *timeline = m_timeline->timeline();
    timeline->frameRange();
    QCOMPARE(timeline->keyFrames(), (std::vector<double>{0, 24, 48}));

    // Scrub on the ruler.
    QTest::mouseClick(
        timeline, Qt::LeftButton, Qt::NoModifier, QPoint(qRound(m_axis->x(17, timeline)), 8));
    QCOMPARE(m_document->frame(), 17.0);
    // Jumps.
    m_timeline->jumpToNextKey();
    QCOMPARE(m_document->frame(), 24.0);
    m_timeline->jumpToPreviousKey();
    QCOMPARE(m_document->frame(), 0.0);
    m_timeline->jumpToEnd();
    QCOMPARE(m_document->frame(), 48.0);
    m_timeline->jumpToStart();
    QCOMPARE(m_document->frame(), 0.0);

    // Drag the diamond at 24 to 30: one undo step.
    const Channel before = theta2();
    const QPoint start = timeline->diamondPos(24);
    QTest::mousePress(timeline, Qt::LeftButton, Qt::NoModifier, start);
    for (int f = 25; f <= 30; ++f)
        QTest::mouseMove(timeline, QPoint(qRound(m_axis->x(f, timeline)), start.y()));
    QTest::mouseRelease(timeline,
                        Qt::LeftButton,
                        Qt::NoModifier,
                        QPoint(qRound(m_axis->x(30, timeline)), start.y()));
    QCOMPARE(timeline->keyFrames(), (std::vector<double>{0, 30, 48}));
    QCOMPARE(m_document->undoStack()->count(), 1);
    checkUndoRedo(before, theta2());

    // Delete it.
    const Channel retimed = theta2();
    timeline->setFocus();
    QTest::mouseClick(timeline, Qt::LeftButton, Qt::NoModifier, timeline->diamondPos(30));
    QCOMPARE(timeline->selectedFrames(), (std::set<double>{30}));
    QTest::keyClick(timeline, Qt::Key_Delete);
    QCOMPARE(timeline->keyFrames(), (std::vector<double>{0, 48}));
    checkUndoRedo(retimed, theta2());
}

void TestCurveEditor::playbackDropsFrames()
{
    bool finished = false;
    QCOMPARE(playbackFrame(0, 0.0, 24, 0, 48, true), 0.0);
    QCOMPARE(playbackFrame(0, 0.5, 24, 0, 48, true), 12.0);
    QCOMPARE(playbackFrame(10, 1.0, 24, 0, 48, true), 34.0);
    // 2.1 s at 24 fps from 0: frame 50.4 → wraps over the 49 frames 0..48 to frame 1.
    QCOMPARE(playbackFrame(0, 2.1, 24, 0, 48, true), 1.0);
    QCOMPARE(playbackFrame(0, 2.1, 24, 0, 48, false, &finished), 48.0);
    QVERIFY(finished);

    // Real playback keeps to the clock.
    m_timeline = std::make_unique<TimelineDock>(m_axis.get());
    m_timeline->setDocument(m_document.get());
    m_timeline->setPlaying(true);
    QVERIFY(m_timeline->isPlaying());
    QTest::qWait(500);
    const double frame = m_document->frame();
    m_timeline->setPlaying(false);
    QVERIFY2(frame >= 9 && frame <= 14, qPrintable(QString::number(frame)));
    qInfo("playback: %d frames shown, %d dropped in 0.5 s",
          m_timeline->shownFrames(),
          m_timeline->droppedFrames());
}

QTEST_MAIN(TestCurveEditor)
#include "tst_curveeditor.moc"
