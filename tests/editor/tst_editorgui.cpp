#include "app/editor/mainwindow.h"
#include "model/edits.h"
#include "tests/support/editorwindow.h"
#include "views/propertiesdock.h"
#include "views/viewport.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTest>

using namespace nereid;

/// The real editor window driven by mouse and key events (needs a display: runs under xvfb).
class TestEditorGui : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void clickPicksBallWhereDrawn();
    void paperKeys_data();
    void paperKeys();
    void dragChangesDofAndUndoRestores();
    void collisionRefusalShowsStatus();

private:
    QPoint centerOnScreen(int id) const;
    void click(int id);

    std::unique_ptr<MainWindow> m_window;
};

void TestEditorGui::initTestCase()
{
    test::useTestSettings(QStringLiteral("tst_editorgui"));
}

void TestEditorGui::init()
{
    m_window = std::make_unique<MainWindow>();
    QVERIFY(m_window->openFile(QStringLiteral(":/creatures/octopus.nereid"), true));
    const QString failed = test::showAndActivate(*m_window, {1400, 900});
    QVERIFY2(failed.isEmpty(), qPrintable(failed));
    m_window->viewport()->setFocus();
    QTest::qWait(50);
}

void TestEditorGui::cleanup()
{
    // Modified documents would ask to save on close; discard quietly.
    m_window->document()->undoStack()->setClean();
    m_window.reset();
}

QPoint TestEditorGui::centerOnScreen(int id) const
{
    const Document *document = m_window->document();
    const int slot = document->graph().slotOf(id);
    return m_window->viewport()->project(document->pose().centers[slot]).toPoint();
}

void TestEditorGui::click(int id)
{
    QTest::mouseClick(m_window->viewport(), Qt::LeftButton, Qt::NoModifier, centerOnScreen(id));
}

void TestEditorGui::clickPicksBallWhereDrawn()
{
    Viewport *viewport = m_window->viewport();
    QCOMPARE(viewport->errorMessage(), QString());
    // The mantle (ball 1) is the largest ball: its centre is drawn unobstructed.
    const QPoint at = centerOnScreen(1);
    const QColor before = viewport->grabFramebuffer().pixelColor(at);
    click(1);
    QCOMPARE(m_window->document()->selection(), std::vector<int>{1});
    // The selection colour is drawn exactly there.
    const QColor after = viewport->grabFramebuffer().pixelColor(at);
    QVERIFY2(after != before, qPrintable(after.name()));
    QVERIFY2(after.red() > 150 && after.green() > 120 && after.blue() < 90,
             qPrintable(after.name()));
    // A click on empty space clears the selection.
    QTest::mouseClick(viewport, Qt::LeftButton, Qt::NoModifier, QPoint(5, 5));
    QVERIFY(m_window->document()->selection().empty());
}

void TestEditorGui::paperKeys_data()
{
    QTest::addColumn<int>("key");
    QTest::addColumn<int>("ball");
    QTest::addColumn<QString>("command");
    QTest::newRow("a add") << int(Qt::Key_A) << 2 << QStringLiteral("Add");
    QTest::newRow("i insert") << int(Qt::Key_I) << 1 << QStringLiteral("Insert");
    QTest::newRow("d delete") << int(Qt::Key_D) << 2 << QStringLiteral("Delete");
    QTest::newRow("t triplet") << int(Qt::Key_T) << 2 << QStringLiteral("Triplet");
    QTest::newRow("q quadruplet") << int(Qt::Key_Q) << 5 << QStringLiteral("Quadruplet");
    QTest::newRow("[ smooth") << int(Qt::Key_BracketLeft) << 3 << QStringLiteral("Smooth");
    QTest::newRow("] unsmooth") << int(Qt::Key_BracketRight) << 4 << QStringLiteral("Unsmooth");
}

void TestEditorGui::paperKeys()
{
    QFETCH(int, key);
    QFETCH(int, ball);
    QFETCH(QString, command);
    Document *document = m_window->document();
    document->setSelection({ball});
    const QByteArray before = document->serialize();
    // Shortcuts reach only the active window; on a loaded display it can lose that between
    // init() and here.
    QVERIFY(test::activateAndWait(m_window.get()));
    QTest::keyClick(m_window->viewport(), Qt::Key(key));
    QUndoStack *stack = document->undoStack();
    const QString status = m_window->statusBar()->currentMessage();
    if (stack->count() == 0) {
        // Refused (say, a collision): then the status bar says why and nothing changed.
        QVERIFY2(status.contains(QStringLiteral("refused")), qPrintable(status));
        QCOMPARE(document->serialize(), before);
        return;
    }
    QCOMPARE(stack->count(), 1);
    QCOMPARE(stack->text(0), command);
    QVERIFY(document->serialize() != before);
    QTest::keyClick(m_window->viewport(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(document->serialize(), before);
    QTest::keyClick(m_window->viewport(), Qt::Key_Y, Qt::ControlModifier);
    QVERIFY(document->serialize() != before);
}

void TestEditorGui::dragChangesDofAndUndoRestores()
{
    Document *document = m_window->document();
    // The mantle tip (ball 2, a Ball1) on top of the mantle: drag it sideways.
    const int id = 2;
    const double theta1 = document->graph().find(id)->theta1.evaluate(0);
    const double theta2 = document->graph().find(id)->theta2.evaluate(0);
    const QByteArray before = document->serialize();
    QPoint at = centerOnScreen(id);
    Viewport *viewport = m_window->viewport();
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
    const Ball *ball = document->graph().find(id);
    QVERIFY(ball->theta1.evaluate(0) != theta1 || ball->theta2.evaluate(0) != theta2);
    QCOMPARE(document->undoStack()->count(), 1);
    QTest::keyClick(viewport, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(document->serialize(), before);
}

void TestEditorGui::collisionRefusalShowsStatus()
{
    Document *document = m_window->document();
    // Find a ball whose radius, grown, makes it collide (checked on a copy of the scene).
    int id = -1;
    double radiusValue = 0;
    for (int slot : document->graph().order()) {
        const Ball &ball = document->graph().atSlot(slot);
        for (double factor : {3.0, 6.0}) {
            Scene probe = document->scene();
            const double value = ball.radius.evaluate(0) * factor;
            const auto refusal
                = probe.tryApply(setDof(probe, ball.id, Dof::Radius, value, false).change);
            if (refusal && !refusal->collisions.empty() && id < 0) {
                id = ball.id;
                radiusValue = value;
            }
        }
    }
    QVERIFY(id >= 0);
    document->setSelection({id});
    auto *properties = m_window->findChild<PropertiesDock *>();
    QVERIFY(properties);
    QDoubleSpinBox *radius = properties->spinBox(Dof::Radius);
    QVERIFY(radius);
    const QByteArray before = document->serialize();
    radius->setValue(radiusValue);
    const QString status = m_window->statusBar()->currentMessage();
    QVERIFY2(status.contains(QStringLiteral("would collide")), qPrintable(status));
    QCOMPARE(document->serialize(), before);
    QCOMPARE(document->undoStack()->count(), 0);
    // The spin box snaps back to the value the document holds.
    QCOMPARE(radius->value(), document->graph().find(id)->radius.evaluate(0));
}

QTEST_MAIN(TestEditorGui)
#include "tst_editorgui.moc"
