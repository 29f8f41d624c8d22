#include "app/editor/mainwindow.h"
#include "model/commands/channeledits.h"
#include "model/documentio.h"
#include "tests/support/editorwindow.h"
#include "views/curveeditordock.h"
#include "views/curveeditorwidget.h"
#include "views/timelinedock.h"
#include "views/viewport.h"

#include <QAction>
#include <QApplication>
#include <QStandardPaths>
#include <QTest>

using namespace nereid;

/// The animation side of the real editor window: auto-key posing in the viewport, the curve
/// editor's keys winning over the window's shortcuts, the playback shortcuts (needs a display).
class TestAnimationGui : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void autoKeyDragKeysChangedDofsOnly();
    void curveEditorKeysWinOverWindowShortcuts();
    void playbackShortcuts();

private:
    std::unique_ptr<MainWindow> m_window;
};

void TestAnimationGui::initTestCase()
{
    test::useTestSettings(QStringLiteral("tst_animationgui"));
}

void TestAnimationGui::init()
{
    m_window = std::make_unique<MainWindow>();
    QVERIFY(m_window->openFile(QStringLiteral(":/creatures/octopus.nereid"), true));
    const QString failed = test::showAndActivate(*m_window, {1400, 1000});
    QVERIFY2(failed.isEmpty(), qPrintable(failed));
}

void TestAnimationGui::cleanup()
{
    m_window->document()->undoStack()->setClean();
    m_window.reset();
}

void TestAnimationGui::autoKeyDragKeysChangedDofsOnly()
{
    Document *document = m_window->document();
    auto *autoKey = m_window->findChild<QAction *>(QStringLiteral("actionAutoKey"));
    QVERIFY(autoKey);
    autoKey->setChecked(true);
    QVERIFY(document->isAutoKey());
    document->setFrame(12);
    const DocumentData before = document->toData();

    const int id = 2; // the mantle tip, a Ball1
    Viewport *viewport = m_window->viewport();
    QPoint at = viewport->project(document->pose().centers[document->graph().slotOf(id)]).toPoint();
    QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, at);
    for (int step = 0; step < 8; ++step) {
        at += QPoint(6, 2);
        QMouseEvent move(QEvent::MouseMove,
                         at,
                         viewport->mapToGlobal(at),
                         Qt::NoButton,
                         Qt::LeftButton,
                         Qt::NoModifier);
        QApplication::sendEvent(viewport, &move);
    }
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, at);
    QCOMPARE(document->undoStack()->count(), 1);

    int keyed = 0;
    for (int slot : document->graph().order()) {
        const Ball &ball = document->graph().atSlot(slot);
        const Ball &old = *before.graph.find(ball.id);
        if (ball.id != id) {
            QVERIFY2(ball == old, qPrintable(QStringLiteral("ball %1 changed").arg(ball.id)));
            continue;
        }
        for (Dof dof : channelDofs(ball.kind())) {
            const Channel &now = *ball.channel(dof);
            const Channel &was = *old.channel(dof);
            if (std::abs(now.evaluate(12) - was.evaluate(12)) > 1e-9) {
                // Changed: keyed at 12, with a new auto-clamped key.
                QCOMPARE(now.keys().size(), std::size_t(1));
                QCOMPARE(now.keys()[0].frame, 12.0);
                QCOMPARE(now.keys()[0].handles, HandleType::AutoClamped);
                ++keyed;
            } else {
                QVERIFY2(now == was, qPrintable(dofName(dof)));
            }
        }
    }
    QVERIFY(keyed >= 1);
    // At frame 0 the keyed channels hold the key's value (one key: constant curve).
    document->undoStack()->undo();
    QCOMPARE(document->serialize(), serializeDocument(before));
}

void TestAnimationGui::curveEditorKeysWinOverWindowShortcuts()
{
    Document *document = m_window->document();
    document->setSelection({2});
    CurveEditorWidget *editor = m_window->curveEditorDock()->editor();
    QVERIFY(editor->isVisible());
    QCOMPARE(editor->channels().size(), std::size_t(3)); // θ1, θ2, radius
    editor->setFocus();
    document->setFrame(5);
    const int balls = document->graph().size();
    QTest::keyClick(editor, Qt::Key_I); // in the viewport I inserts a ball
    QCOMPARE(document->graph().size(), balls);
    const Ball *ball = document->graph().find(2);
    QCOMPARE(ball->theta1.keys().size(), std::size_t(1));
    QCOMPARE(ball->radius.keys().size(), std::size_t(1));
    editor->frameAll();
    if (!qEnvironmentVariableIsEmpty("NEREID_SCREENSHOT")) {
        document->setSelection({2, 5});
        QTest::qWait(200);
        m_window->grab().save(qEnvironmentVariable("NEREID_SCREENSHOT"));
    }
}

void TestAnimationGui::playbackShortcuts()
{
    Document *document = m_window->document();
    TimelineDock *timeline = m_window->timelineDock();
    m_window->viewport()->setFocus();
    QVERIFY(test::activateAndWait(m_window.get())); // shortcuts reach only the active window
    QTest::keyClick(m_window->viewport(), Qt::Key_Right, Qt::ShiftModifier);
    QCOMPARE(document->frame(), document->lastFrame());
    QTest::keyClick(m_window->viewport(), Qt::Key_Left, Qt::ShiftModifier);
    QCOMPARE(document->frame(), document->firstFrame());
    QTest::keyClick(m_window->viewport(), Qt::Key_Space);
    QVERIFY(timeline->isPlaying());
    QTest::qWait(400);
    QTest::keyClick(m_window->viewport(), Qt::Key_Space);
    QVERIFY(!timeline->isPlaying());
    QVERIFY(document->frame() > document->firstFrame());
    qInfo("playback of %d balls: %d frames shown, %d dropped in 0.4 s",
          document->graph().size(),
          timeline->shownFrames(),
          timeline->droppedFrames());
}

QTEST_MAIN(TestAnimationGui)
#include "tst_animationgui.moc"
