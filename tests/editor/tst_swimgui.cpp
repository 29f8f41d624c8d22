#include "app/editor/mainwindow.h"
#include "model/documentio.h"
#include "model/swimedit.h"
#include "tests/support/editorwindow.h"
#include "tests/support/randomcreature.h"
#include "views/swimcycledialog.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QRadioButton>
#include <QScreen>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTest>

using namespace nereid;

/// Animation ▸ Swim Cycle on the real editor window: the action follows the selection, the
/// dialog writes cyclic keys on the chain as one undo step, refuses a colliding cycle naming the
/// frame and the balls (changing nothing), and remembers its values.
class TestSwimGui : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void actionFollowsSelection();
    void generateAndUndo_data();
    void generateAndUndo();
    void collidingCycleIsRefused();
    void lastValuesAreRemembered();

private:
    SwimCycleDialog *openDialog(int ball);
    std::unique_ptr<MainWindow> m_window;
};

namespace {

/// A straight tail of \a n Ball1s (radius shrinking) on a root, no animation.
DocumentData straightTail(int n)
{
    DocumentData data;
    data.name = QStringLiteral("tail");
    data.firstFrame = 0;
    data.lastFrame = 24;
    data.graph = test::taperedChain(n);
    return data;
}

/// With NEREID_SHOTS=DIR, saves the whole screen (window and dialog) as DIR/NAME.png.
void shoot(const char *name)
{
    const QString dir = qEnvironmentVariable("NEREID_SHOTS");
    if (!dir.isEmpty())
        QGuiApplication::primaryScreen()->grabWindow(0).save(dir + u'/' + QLatin1String(name)
                                                             + QStringLiteral(".png"));
}

QAction *action(MainWindow *window, const char *name)
{
    return window->findChild<QAction *>(QString::fromLatin1(name));
}

} // namespace

void TestSwimGui::initTestCase()
{
    test::useTestSettings(QStringLiteral("tst_swimgui"));
}

void TestSwimGui::init()
{
    QSettings().remove(QStringLiteral("swimCycleDialog"));
    m_window = std::make_unique<MainWindow>();
    m_window->document()->reset(straightTail(12));
    m_window->resize(1400, 1000);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
}

void TestSwimGui::cleanup()
{
    m_window->document()->undoStack()->setClean();
    m_window.reset();
}

SwimCycleDialog *TestSwimGui::openDialog(int ball)
{
    m_window->document()->setSelection({ball});
    QAction *swim = action(m_window.get(), "actionSwimCycle");
    if (!swim || !swim->isEnabled())
        return nullptr;
    swim->trigger();
    auto *dialog = m_window->findChild<SwimCycleDialog *>();
    if (dialog && !QTest::qWaitForWindowExposed(dialog))
        return nullptr;
    return dialog;
}

void TestSwimGui::actionFollowsSelection()
{
    QAction *swim = action(m_window.get(), "actionSwimCycle");
    QVERIFY(swim);
    QVERIFY(!swim->toolTip().isEmpty());
    QVERIFY(!swim->isEnabled());
    m_window->document()->setSelection({3});
    QVERIFY(swim->isEnabled());
    m_window->document()->setSelection({});
    QVERIFY(!swim->isEnabled());
}

void TestSwimGui::generateAndUndo_data()
{
    QTest::addColumn<int>("style");
    QTest::addColumn<int>("start");
    for (SwimStyle s : {SwimStyle::Anguilliform,
                        SwimStyle::Carangiform,
                        SwimStyle::Thunniform,
                        SwimStyle::OctopusArm,
                        SwimStyle::JellyfishBell})
        QTest::newRow(swimStyleName(s)) << int(s) << 1;
    QTest::newRow("from the root") << int(SwimStyle::Carangiform) << 0;
    QTest::newRow("mid-tail") << int(SwimStyle::Anguilliform) << 5;
}

void TestSwimGui::generateAndUndo()
{
    QFETCH(int, style);
    QFETCH(int, start);
    Document *document = m_window->document();
    const QByteArray before = document->serialize();
    SwimCycleDialog *dialog = openDialog(start);
    QVERIFY(dialog);
    QVERIFY(dialog->isVisible());
    // Choosing a style fills in its preset.
    QComboBox *styles = dialog->styleBox();
    styles->setCurrentIndex(styles->findData(style));
    emit styles->activated(styles->currentIndex());
    const SwimParameters preset = swimPreset(SwimStyle(style));
    QCOMPARE(dialog->wavelengthBox()->value(), preset.wavelength);
    QCOMPARE(dialog->keysBox()->value(), preset.keysPerCycle);
    QCOMPARE(dialog->periodBox()->value(), 24.0); // the document's loop
    if (style == int(SwimStyle::Carangiform) && start == 1)
        shoot("swim-dialog");

    QTest::mouseClick(dialog->okButton(), Qt::LeftButton);
    QTRY_VERIFY(!m_window->findChild<SwimCycleDialog *>());
    QCOMPARE(document->undoStack()->count(), 1);
    const std::vector<int> chain = swimChainBalls(document->graph(), start);
    QCOMPARE(int(chain.size()), start == 0 ? 12 : 13 - start);
    for (int id : chain) {
        const Channel &theta2 = document->graph().find(id)->theta2;
        QVERIFY2(theta2.isAnimated(), qPrintable(QStringLiteral("ball %1").arg(id)));
        QCOMPARE(int(theta2.keys().size()), preset.keysPerCycle + 1);
        QCOMPARE(theta2.extrapolation(), Extrapolation::Cycle);
        QVERIFY(!document->graph().find(id)->theta1.isAnimated());
    }
    if (style == int(SwimStyle::Carangiform) && start == 1) {
        m_window->document()->setFrame(6);
        QTest::qWait(100);
        shoot("swim-applied");
    }
    QVERIFY2(m_window->statusBar()->currentMessage().contains(QStringLiteral("Swim cycle")),
             qPrintable(m_window->statusBar()->currentMessage()));

    // One undo takes every key away again.
    action(m_window.get(), "actionUndo")->trigger();
    QCOMPARE(document->serialize(), before);
    action(m_window.get(), "actionRedo")->trigger();
    QVERIFY(document->graph().find(chain.back())->theta2.isAnimated());
}

void TestSwimGui::collidingCycleIsRefused()
{
    Document *document = m_window->document();
    document->reset(straightTail(20));
    const QByteArray before = document->serialize();
    SwimCycleDialog *dialog = openDialog(1);
    QVERIFY(dialog);
    QComboBox *styles = dialog->styleBox();
    styles->setCurrentIndex(styles->findData(int(SwimStyle::Anguilliform)));
    emit styles->activated(styles->currentIndex());
    dialog->amplitudeBox()->setValue(0.6); // so large that the body folds onto itself
    dialog->wavelengthBox()->setValue(0.65);
    QTest::mouseClick(dialog->okButton(), Qt::LeftButton);
    QTest::qWait(20);
    shoot("swim-refused");
    // Refused: the dialog stays, says where, and nothing changed.
    QVERIFY(dialog->isVisible());
    QCOMPARE(m_window->findChild<SwimCycleDialog *>(), dialog);
    QVERIFY2(dialog->message().contains(QStringLiteral("at frame ")),
             qPrintable(dialog->message()));
    QVERIFY2(dialog->message().contains(QStringLiteral("would collide")),
             qPrintable(dialog->message()));
    const QString status = m_window->statusBar()->currentMessage();
    QVERIFY2(status.contains(QStringLiteral("refused")) && status.contains(QStringLiteral("frame")),
             qPrintable(status));
    QCOMPARE(document->undoStack()->count(), 0);
    QCOMPARE(document->serialize(), before);

    // A gentler wave on the same dialog goes through.
    dialog->amplitudeBox()->setValue(0.15);
    QVERIFY(dialog->message().isEmpty()); // the stale refusal is gone
    dialog->wavelengthBox()->setValue(0.65);
    QTest::mouseClick(dialog->okButton(), Qt::LeftButton);
    QTRY_VERIFY(!m_window->findChild<SwimCycleDialog *>());
    QCOMPARE(document->undoStack()->count(), 1);
}

void TestSwimGui::lastValuesAreRemembered()
{
    SwimCycleDialog *dialog = openDialog(2);
    QVERIFY(dialog);
    QComboBox *styles = dialog->styleBox();
    styles->setCurrentIndex(styles->findData(int(SwimStyle::OctopusArm)));
    emit styles->activated(styles->currentIndex());
    dialog->amplitudeBox()->setValue(0.12);
    dialog->speedMode()->setChecked(true);
    dialog->speedBox()->setValue(0.5);
    dialog->strouhalBox()->setValue(0.25);
    const double period = dialog->parameters().period;
    QCOMPARE(period, periodFromStrouhal(0.25, 0.5, 0.12, m_window->document()->fps()));
    QTest::mouseClick(dialog->okButton(), Qt::LeftButton);
    QTRY_VERIFY(!m_window->findChild<SwimCycleDialog *>());
    QCOMPARE(m_window->document()->undoStack()->count(), 1);
    // The keys span the period the speed gave.
    const Channel &theta2 = m_window->document()->graph().find(2)->theta2;
    QVERIFY(std::abs(theta2.keys().back().frame - theta2.keys().front().frame - period) < 1e-9);

    dialog = openDialog(2);
    QVERIFY(dialog);
    QCOMPARE(dialog->styleBox()->currentData().toInt(), int(SwimStyle::OctopusArm));
    QCOMPARE(dialog->amplitudeBox()->value(), 0.12);
    QVERIFY(dialog->speedMode()->isChecked());
    QCOMPARE(dialog->strouhalBox()->value(), 0.25);
    QCOMPARE(dialog->parameters().period, period);
    dialog->reject();
}

QTEST_MAIN(TestSwimGui)
#include "tst_swimgui.moc"
