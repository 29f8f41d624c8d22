// Animation ▸ Check Animation for Collisions in the real editor window: every whole frame is
// checked, the colliding frames are listed, and clicking one goes there and selects the pair.
#include "app/editor/mainwindow.h"
#include "tests/support/editorwindow.h"
#include "views/collisionsdock.h"

#include <QAction>
#include <QApplication>
#include <QListWidget>
#include <QStandardPaths>
#include <QTest>

using namespace nereid;

class TestCollisionsGui : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void listsCollidingFramesAndGoesThere();
    void cleanExampleHasNone();
};

namespace {

// A root with two children: the second swings from 90° to 0° over frames 0–10, so the two
// children (radius 1, 2 from the root's centre) collide once the angle between them is under 60°,
// i.e. from frame 4 on.
DocumentData swingingPair()
{
    DocumentData data;
    data.name = QStringLiteral("swing");
    data.firstFrame = 0;
    data.lastFrame = 10;
    Ball root;
    root.id = 0;
    Ball a;
    a.id = 1;
    a.parents = {0};
    Ball b;
    b.id = 2;
    b.parents = {0};
    Key k0;
    k0.frame = 0;
    k0.value = 90;
    Key k1;
    k1.frame = 10;
    k1.value = 0;
    b.theta2.setKeys({k0, k1});
    data.graph = BallGraph({root, a, b});
    return data;
}

} // namespace

void TestCollisionsGui::initTestCase()
{
    test::useTestSettings(QStringLiteral("tst_collisionsgui"));
}

void TestCollisionsGui::listsCollidingFramesAndGoesThere()
{
    MainWindow window;
    window.document()->reset(swingingPair());
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto *check = window.findChild<QAction *>(QStringLiteral("actionCheckAnimationCollisions"));
    QVERIFY(check);
    check->trigger();
    auto *dock = window.findChild<CollisionsDock *>();
    QVERIFY(dock);
    QVERIFY(dock->isVisible());
    QListWidget *list = dock->list();
    QCOMPARE(list->count(), 7); // frames 4..10, one pair each
    for (int row = 0; row < list->count(); ++row) {
        QCOMPARE(list->item(row)->data(Qt::UserRole).toInt(), 4 + row);
        QCOMPARE(list->item(row)->data(Qt::UserRole + 1).toInt(), 1);
        QCOMPARE(list->item(row)->data(Qt::UserRole + 2).toInt(), 2);
    }

    QListWidgetItem *item = list->item(2);
    list->scrollToItem(item);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(item).center());
    QCOMPARE(window.document()->frame(), 6.0);
    QCOMPARE(window.document()->selection(), (std::vector<int>{1, 2}));
}

void TestCollisionsGui::cleanExampleHasNone()
{
    MainWindow window;
    QVERIFY(window.openFile(QStringLiteral(":/creatures/octopus.nereid"), true));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto *check = window.findChild<QAction *>(QStringLiteral("actionCheckAnimationCollisions"));
    QVERIFY(check);
    check->trigger();
    QCOMPARE(window.findChild<CollisionsDock *>()->list()->count(), 0);
}

QTEST_MAIN(TestCollisionsGui)
#include "tst_collisionsgui.moc"
