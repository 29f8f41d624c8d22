// File ▸ Examples in the real editor window: one entry per built-in creature, each opening it,
// with "Save changes?" asked first as for Open.
#include "app/editor/mainwindow.h"
#include "model/edits.h"
#include "tests/support/editorwindow.h"

#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QStandardPaths>
#include <QTest>

using namespace nereid;

class TestExamplesMenu : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void opensEachCreature_data();
    void opensEachCreature();
    void asksToSaveChanges();
};

void TestExamplesMenu::initTestCase()
{
    test::useTestSettings(QStringLiteral("tst_examplesmenu"));
}

void TestExamplesMenu::opensEachCreature_data()
{
    QTest::addColumn<QString>("action");
    QTest::addColumn<QString>("name");
    for (const char *name : {"eel", "fish", "jellyfish", "manta", "octopus"}) {
        QString title = QLatin1String(name);
        title[0] = title[0].toUpper();
        QTest::newRow(name) << QStringLiteral("actionExample") + title << QString::fromLatin1(name);
    }
}

void TestExamplesMenu::opensEachCreature()
{
    QFETCH(QString, action);
    QFETCH(QString, name);
    MainWindow window;
    auto *menu = window.findChild<QMenu *>(QStringLiteral("menuExamples"));
    QVERIFY(menu);
    QCOMPARE(menu->actions().size(), 5);
    auto *example = window.findChild<QAction *>(action);
    QVERIFY(example);
    example->trigger();
    QCOMPARE(window.document()->name(), name);
    QCOMPARE(window.document()->filePath(), QStringLiteral(":/creatures/%1.nereid").arg(name));
    QVERIFY(!window.document()->hasFile());
    QVERIFY(!window.document()->isModified());
}

void TestExamplesMenu::asksToSaveChanges()
{
    MainWindow window;
    QVERIFY(window.openFile(QStringLiteral(":/creatures/fish.nereid"), true));
    const std::optional<Refusal> refusal = window.document()->perform(
        scaleAngles(window.document()->scene(), std::nullopt, kSmoothFactor),
        QStringLiteral("Smooth"));
    QVERIFY(!refusal);
    QVERIFY(window.document()->isModified());
    int asked = 0;
    window.setPrompt(
        [&](QMessageBox::Icon, const QString &, const QString &, QMessageBox::StandardButtons) {
            ++asked;
            return QMessageBox::Cancel;
        });
    window.findChild<QAction *>(QStringLiteral("actionExampleEel"))->trigger();
    QCOMPARE(asked, 1);
    QCOMPARE(window.document()->name(), QStringLiteral("fish")); // cancelled: nothing opened
    window.setPrompt(
        [&](QMessageBox::Icon, const QString &, const QString &, QMessageBox::StandardButtons) {
            ++asked;
            return QMessageBox::Discard;
        });
    window.findChild<QAction *>(QStringLiteral("actionExampleEel"))->trigger();
    QCOMPARE(asked, 2);
    QCOMPARE(window.document()->name(), QStringLiteral("eel"));
}

QTEST_MAIN(TestExamplesMenu)
#include "tst_examplesmenu.moc"
