// `nereid-cli render` as a user runs it: images of the requested size per frame, the creature
// drawn over the background, the skin with --skin, and clear errors — including when there is
// no display at all. Runs on the real platform (scripts/test wraps CTest in xvfb-run).
#include <QImage>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QTest>

namespace {

struct Run
{
    int exitCode = -1;
    QByteArray out, err;
};

Run cli(const QStringList &arguments,
        const QProcessEnvironment &environment = QProcessEnvironment::systemEnvironment())
{
    QProcess process;
    process.setProcessEnvironment(environment);
    process.start(QStringLiteral(NEREID_CLI), QStringList{QStringLiteral("render")} + arguments);
    process.waitForFinished(300000);
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
            process.readAllStandardOutput(),
            process.readAllStandardError()};
}

// Pixels that differ clearly from the top-left corner's (the background there).
int foregroundPixels(const QImage &image)
{
    const QRgb background = image.pixel(0, 0);
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            if (std::abs(qRed(p) - qRed(background)) + std::abs(qGreen(p) - qGreen(background))
                    + std::abs(qBlue(p) - qBlue(background))
                > 60)
                ++count;
        }
    return count;
}

} // namespace

class TestRender : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void framesAsImages();
    void skinDiffersFromBalls();
    void usageErrors_data();
    void usageErrors();
    void noDisplaySaysWhatItNeeds();
};

void TestRender::initTestCase()
{
    QVERIFY2(qEnvironmentVariableIsSet("DISPLAY"),
             "tst_render draws with OpenGL: run it under xvfb-run -a (scripts/test does)");
}

void TestRender::framesAsImages()
{
    QTemporaryDir dir;
    const Run run = cli({QStringLiteral(":/creatures/fish.nereid"),
                         QStringLiteral("--frames"),
                         QStringLiteral("2:4"),
                         QStringLiteral("--size"),
                         QStringLiteral("160x120"),
                         QStringLiteral("-o"),
                         dir.filePath(QStringLiteral("fish_%04d.png"))});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(run.out.count('\n'), 3);
    for (const char *name : {"fish_0002.png", "fish_0003.png", "fish_0004.png"}) {
        const QImage image(dir.filePath(QString::fromLatin1(name)));
        QVERIFY2(!image.isNull(), name);
        QCOMPARE(image.size(), QSize(160, 120));
        // The camera frames the creature: it fills a good part of the picture, not all of it.
        const int drawn = foregroundPixels(image);
        QVERIFY2(drawn > 160 * 120 / 20 && drawn < 160 * 120, name);
    }
}

void TestRender::skinDiffersFromBalls()
{
    QTemporaryDir dir;
    const QString balls = dir.filePath(QStringLiteral("balls.png"));
    const QString skin = dir.filePath(QStringLiteral("skin.png"));
    const QStringList common{QStringLiteral(":/creatures/eel.nereid"),
                             QStringLiteral("--frame"),
                             QStringLiteral("3"),
                             QStringLiteral("--size"),
                             QStringLiteral("200x150")};
    QCOMPARE(cli(common + QStringList{QStringLiteral("-o"), balls}).exitCode, 0);
    const Run run = cli(common + QStringList{QStringLiteral("--skin"), QStringLiteral("-o"), skin});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const QImage a(balls), b(skin);
    QCOMPARE(a.size(), b.size());
    QVERIFY(foregroundPixels(b) > 200 * 150 / 30);
    QVERIFY(a != b);
}

void TestRender::usageErrors_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("message");
    const QString fish = QStringLiteral(":/creatures/fish.nereid");
    const QString out = QStringLiteral("/tmp/nereid-render-test-%04d.png");
    QTest::newRow("no output") << QStringList{fish} << 1 << QStringLiteral("-o OUT");
    QTest::newRow("bad size") << QStringList{fish,
                                             QStringLiteral("--size"),
                                             QStringLiteral("10x10"),
                                             QStringLiteral("-o"),
                                             out}
                              << 1 << QStringLiteral("--size");
    QTest::newRow("range without pattern") << QStringList{fish,
                                                          QStringLiteral("--frames"),
                                                          QStringLiteral("0:3"),
                                                          QStringLiteral("-o"),
                                                          QStringLiteral("/tmp/one.png")}
                                           << 1 << QStringLiteral("pattern");
    QTest::newRow("unknown option")
        << QStringList{fish, QStringLiteral("--fast"), QStringLiteral("-o"), out} << 1
        << QStringLiteral("--fast");
    QTest::newRow("missing file") << QStringList{QStringLiteral("/nonexistent/x.nereid"),
                                                 QStringLiteral("-o"),
                                                 out}
                                  << 2 << QStringLiteral("/nonexistent/x.nereid");
}

void TestRender::usageErrors()
{
    QFETCH(QStringList, arguments);
    QFETCH(int, exitCode);
    QFETCH(QString, message);
    const Run run = cli(arguments);
    QCOMPARE(run.exitCode, exitCode);
    QVERIFY2(run.err.contains(message.toUtf8()), run.err.constData());
    QVERIFY(run.out.isEmpty());
}

void TestRender::noDisplaySaysWhatItNeeds()
{
    QProcessEnvironment bare = QProcessEnvironment::systemEnvironment();
    for (const char *name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
        bare.remove(QString::fromLatin1(name));
    QTemporaryDir dir;
    const Run run = cli({QStringLiteral(":/creatures/fish.nereid"),
                         QStringLiteral("-o"),
                         dir.filePath(QStringLiteral("x.png"))},
                        bare);
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(run.err.contains("needs a display with OpenGL"), run.err.constData());
    QVERIFY2(run.err.contains("xvfb-run"), run.err.constData());
}

QTEST_GUILESS_MAIN(TestRender)
#include "tst_render.moc"
