// nereid-cli as a user runs it (spec section 7): exit codes, JSON shapes, messages.
#include "model/documentio.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace nereid;

namespace {

struct Run
{
    int exitCode = -1;
    QByteArray out, err;
};

// Runs nereid-cli, with `environment` added to the test's own.
Run cli(const QStringList &arguments, const QList<QPair<QString, QString>> &environment = {})
{
    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const auto &[name, value] : environment)
        env.insert(name, value);
    process.setProcessEnvironment(env);
    process.start(QStringLiteral(NEREID_CLI), arguments);
    process.waitForFinished(120000);
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
            process.readAllStandardOutput(),
            process.readAllStandardError()};
}

QString data(const char *name)
{
    return QStringLiteral(NEREID_TEST_DATA "/") + QString::fromLatin1(name);
}

QString write(const QTemporaryDir &dir, const char *name, const QByteArray &content)
{
    const QString path = dir.filePath(QString::fromLatin1(name));
    QFile file(path);
    file.open(QIODevice::WriteOnly);
    file.write(content);
    return path;
}

const QByteArray kCollidingDoc = R"({"format": "nereid", "version": 1, "balls": [
    {"id": 0, "radius": 1},
    {"id": 4, "radius": 1, "translation": [1, 0, 0]},
    {"id": 2, "radius": 1, "translation": [0, 0.5, 0]},
    {"id": 9, "parents": [0], "radius": 0.5, "theta1": {"keys": [{"frame": 0, "value": 0}, {"frame": 4, "value": 180}]}}
]})";

} // namespace

class TestCli : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void usage_data();
    void usage();
    void validate();
    void invalidFilesExit2_data();
    void invalidFilesExit2();
    void pose();
    void collisions();
    void edit();
    void editRefused();
    void skin_data();
    void skin();
    void skinFrames();
    void skinUsage();
    void skinCoarsestResolution_data();
    void skinCoarsestResolution();
    void skinFollowsDocumentPreserveVolume();
    void skinSameOnAnyThreadCount();
};

void TestCli::usage_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<int>("exitCode");
    QTest::newRow("--help") << QStringList{QStringLiteral("--help")} << 0;
    QTest::newRow("nothing") << QStringList{} << 1;
    QTest::newRow("unknown command") << QStringList{QStringLiteral("frobnicate")} << 1;
    QTest::newRow("pose without file") << QStringList{QStringLiteral("pose")} << 1;
    QTest::newRow("bad frame") << QStringList{QStringLiteral("pose"),
                                              data("spec-example.nereid"),
                                              QStringLiteral("--frame"),
                                              QStringLiteral("soon")}
                               << 1;
    QTest::newRow("bad range") << QStringList{QStringLiteral("collisions"),
                                              data("spec-example.nereid"),
                                              QStringLiteral("--frames"),
                                              QStringLiteral("9:2")}
                               << 1;
    QTest::newRow("edit without -o") << QStringList{QStringLiteral("edit"),
                                                    data("spec-example.nereid"),
                                                    QStringLiteral("add"),
                                                    QStringLiteral("0")}
                                     << 1;
    QTest::newRow("unknown edit") << QStringList{QStringLiteral("edit"),
                                                 data("spec-example.nereid"),
                                                 QStringLiteral("explode"),
                                                 QStringLiteral("0"),
                                                 QStringLiteral("-o"),
                                                 QStringLiteral("/tmp/x")}
                                  << 1;
    QTest::newRow("unknown option") << QStringList{QStringLiteral("pose"),
                                                   data("spec-example.nereid"),
                                                   QStringLiteral("--colour")}
                                    << 1;
}

void TestCli::usage()
{
    QFETCH(QStringList, arguments);
    QFETCH(int, exitCode);
    const Run run = cli(arguments);
    QCOMPARE(run.exitCode, exitCode);
    if (exitCode == 0)
        QVERIFY(run.out.contains("Usage: nereid-cli"));
    else
        QVERIFY(!run.err.isEmpty());
}

void TestCli::validate()
{
    const Run run = cli({QStringLiteral("validate"), QStringLiteral(":/creatures/octopus.nereid")});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.isEmpty());
    QVERIFY(run.err.isEmpty());
}

void TestCli::invalidFilesExit2_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QByteArray>("message");
    QTest::newRow("unknown parent")
        << QByteArray(R"({"format": "nereid", "version": 1, "balls": [{"id": 0, "radius": 1}, )"
                      R"({"id": 1, "parents": [0, 42], "radius": 1}]})")
        << QByteArray("balls[1].parents[1]: no ball has id 42");
    QTest::newRow("binary junk") << QByteArray("\x00\xff\xfe{[", 5) << QByteArray("not valid JSON");
    QTest::newRow("empty") << QByteArray() << QByteArray("not valid JSON");
}

void TestCli::invalidFilesExit2()
{
    QFETCH(QByteArray, content);
    QFETCH(QByteArray, message);
    QTemporaryDir dir;
    const QString path = write(dir, "bad.nereid", content);
    for (const char *command : {"validate", "pose", "collisions"}) {
        const Run run = cli({QString::fromLatin1(command), path});
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains(message), run.err.constData());
        QVERIFY(run.err.startsWith(path.toUtf8()));
    }
    const Run missing = cli({QStringLiteral("validate"), dir.filePath(QStringLiteral("none"))});
    QCOMPARE(missing.exitCode, 2);
}

void TestCli::pose()
{
    const Run run = cli({QStringLiteral("pose"),
                         data("spec-example.nereid"),
                         QStringLiteral("--frame"),
                         QStringLiteral("12")});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject result = QJsonDocument::fromJson(run.out).object();
    QCOMPARE(result.value(QStringLiteral("frame")).toDouble(), 12.0);
    const QJsonArray balls = result.value(QStringLiteral("balls")).toArray();
    QCOMPARE(balls.size(), 4);
    for (const QJsonValue &value : balls) {
        const QJsonObject ball = value.toObject();
        QCOMPARE(ball.value(QStringLiteral("center")).toArray().size(), 3);
        QCOMPARE(ball.value(QStringLiteral("axes")).toArray().size(), 3);
        for (const QJsonValue &axis : ball.value(QStringLiteral("axes")).toArray()) {
            const QJsonArray a = axis.toArray();
            const double length = std::hypot(a[0].toDouble(), a[1].toDouble(), a[2].toDouble());
            QVERIFY(std::abs(length - 1) < 1e-9);
        }
        QVERIFY(ball.value(QStringLiteral("satisfied")).toBool());
        QVERIFY(ball.value(QStringLiteral("radius")).toDouble() > 0);
    }
    // Ball 1 at frame 12: theta2 = 2.5° (worked out in tst_kinematics), distance 1.9.
    const QJsonArray c1 = balls[1].toObject().value(QStringLiteral("center")).toArray();
    QVERIFY(std::abs(c1[0].toDouble() - 1.9 * std::cos(2.5 * M_PI / 180)) < 1e-9);
    QVERIFY(std::abs(c1[1].toDouble() - 1.9 * std::sin(2.5 * M_PI / 180)) < 1e-9);
    QCOMPARE(balls[3].toObject().value(QStringLiteral("id")).toInt(), 3);
}

void TestCli::collisions()
{
    QTemporaryDir dir;
    const QString path = write(dir, "overlap.nereid", kCollidingDoc);
    const Run first = cli({QStringLiteral("collisions"), path});
    QCOMPARE(first.exitCode, 0);
    // Frame 0: roots 0, 4, 2 overlap pairwise; ball 9 (at (1.5,0,0), r 0.5) overlaps 4 but is
    // linked only to 0.
    const QJsonObject result = QJsonDocument::fromJson(first.out).object();
    const QJsonArray frames = result.value(QStringLiteral("frames")).toArray();
    QCOMPARE(frames.size(), 1);
    QCOMPARE(frames[0].toObject().value(QStringLiteral("frame")).toDouble(), 0.0);
    const QJsonArray pairs = frames[0].toObject().value(QStringLiteral("pairs")).toArray();
    QCOMPARE(QJsonDocument(pairs).toJson(QJsonDocument::Compact),
             QByteArray("[[0,2],[0,4],[2,4],[4,9]]"));
    // Over frames 0..4 the pair (4, 9) goes away as ball 9 swings round to −x.
    const Run range = cli(
        {QStringLiteral("collisions"), path, QStringLiteral("--frames"), QStringLiteral("0:4")});
    QCOMPARE(range.exitCode, 0);
    const QJsonArray all
        = QJsonDocument::fromJson(range.out).object().value(QStringLiteral("frames")).toArray();
    QCOMPARE(all.size(), 5);
    const QJsonArray last = all[4].toObject().value(QStringLiteral("pairs")).toArray();
    QCOMPARE(QJsonDocument(last).toJson(QJsonDocument::Compact), QByteArray("[[0,2],[0,4],[2,4]]"));
    // A collision-free file: no frames listed, still exit 0.
    const Run clean = cli({QStringLiteral("collisions"),
                           QStringLiteral(":/creatures/octopus.nereid"),
                           QStringLiteral("--frames"),
                           QStringLiteral("0:3")});
    QCOMPARE(clean.exitCode, 0);
    QCOMPARE(QJsonDocument::fromJson(clean.out)
                 .object()
                 .value(QStringLiteral("frames"))
                 .toArray()
                 .size(),
             0);
}

void TestCli::edit()
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("out.nereid"));
    const Run run = cli({QStringLiteral("edit"),
                         data("spec-example.nereid"),
                         QStringLiteral("add"),
                         QStringLiteral("3"),
                         QStringLiteral("-o"),
                         out});
    QCOMPARE(run.exitCode, 0);
    const LoadResult loaded = loadDocument(out);
    QVERIFY2(loaded.document, qPrintable(loaded.error));
    QCOMPARE(loaded.document->graph.size(), 5);
    QCOMPARE(loaded.document->graph.find(4)->parents, std::vector<int>{3});
    // smooth without a ball: the whole model.
    const Run smooth
        = cli({QStringLiteral("edit"), out, QStringLiteral("smooth"), QStringLiteral("-o"), out});
    QCOMPARE(smooth.exitCode, 0);
    const LoadResult smoothed = loadDocument(out);
    QVERIFY(std::abs(smoothed.document->graph.find(1)->theta2.keys()[0].value + 9.5) < 1e-12);
}

void TestCli::editRefused()
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("out.nereid"));
    // Ball 0 is a root: no grandparent for a triplet.
    const Run triplet = cli({QStringLiteral("edit"),
                             data("spec-example.nereid"),
                             QStringLiteral("triplet"),
                             QStringLiteral("1"),
                             QStringLiteral("-o"),
                             out});
    QCOMPARE(triplet.exitCode, 3);
    QVERIFY(triplet.err.contains("no grandparent"));
    QVERIFY(!QFile::exists(out));
    const Run unknown = cli({QStringLiteral("edit"),
                             data("spec-example.nereid"),
                             QStringLiteral("delete"),
                             QStringLiteral("77"),
                             QStringLiteral("-o"),
                             out});
    QCOMPARE(unknown.exitCode, 3);
    QVERIFY(unknown.err.contains("no ball has id 77"));
    // A collision names both balls: balls 0 and 2 touch exactly; unsmoothing bends 2 into 0.
    const QByteArray folded = R"({"format": "nereid", "version": 1, "balls": [
        {"id": 0, "radius": 1}, {"id": 1, "parents": [0], "radius": 1},
        {"id": 2, "parents": [1], "radius": 1, "theta2": 120},
        {"id": 3, "parents": [2], "radius": 1, "theta2": 120}]})";
    const QString path = write(dir, "folded.nereid", folded);
    const Run collide = cli(
        {QStringLiteral("edit"), path, QStringLiteral("unsmooth"), QStringLiteral("-o"), out});
    QCOMPARE(collide.exitCode, 3);
    QVERIFY2(collide.err.contains("ball 0 would collide with ball 2"), collide.err.constData());
}

void TestCli::skin_data()
{
    QTest::addColumn<QString>("suffix");
    for (const char *suffix : {"obj", "ply", "stl", "off"})
        QTest::newRow(suffix) << QString::fromLatin1(suffix);
}

void TestCli::skin()
{
    QFETCH(QString, suffix);
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("skin.") + suffix);
    const Run run = cli({QStringLiteral("skin"),
                         data("spec-example.nereid"),
                         QStringLiteral("-o"),
                         out,
                         QStringLiteral("--frame"),
                         QStringLiteral("6")});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject stats = QJsonDocument::fromJson(run.out).object();
    for (const char *key :
         {"vertices", "faces", "watertight", "volume", "target_volume", "alpha", "ms"})
        QVERIFY2(stats.contains(QLatin1String(key)), key);
    QVERIFY(stats.value(QStringLiteral("watertight")).toBool());
    // Target volume: Σ 4/3 π r³ of radii 1, 0.9, 0.5, 0.3.
    const double target = 4.0 / 3.0 * M_PI * (1 + 0.729 + 0.125 + 0.027);
    QVERIFY(std::abs(stats.value(QStringLiteral("target_volume")).toDouble() - target) < 1e-9);
    QVERIFY(std::abs(stats.value(QStringLiteral("volume")).toDouble() - target) < 1e-3 * target);
    // A closed triangle mesh: F = 2V − 4 (genus 0).
    QCOMPARE(stats.value(QStringLiteral("faces")).toInt(),
             2 * stats.value(QStringLiteral("vertices")).toInt() - 4);
    QVERIFY(QFileInfo(out).size() > 100);
}

void TestCli::skinFrames()
{
    QTemporaryDir dir;
    const QString pattern = dir.filePath(QStringLiteral("frame_%04d.off"));
    const Run run = cli({QStringLiteral("skin"),
                         data("spec-example.nereid"),
                         QStringLiteral("--frames"),
                         QStringLiteral("3:5"),
                         QStringLiteral("-o"),
                         pattern});
    QCOMPARE(run.exitCode, 0);
    for (const char *name : {"frame_0003.off", "frame_0004.off", "frame_0005.off"})
        QVERIFY2(QFile::exists(dir.filePath(QString::fromLatin1(name))), name);
    const QJsonArray frames
        = QJsonDocument::fromJson(run.out).object().value(QStringLiteral("frames")).toArray();
    QCOMPARE(frames.size(), 3);
    // Volume preserved frame by frame.
    for (const QJsonValue &frame : frames) {
        const QJsonObject stats = frame.toObject();
        QVERIFY(std::abs(stats.value(QStringLiteral("volume")).toDouble()
                         - stats.value(QStringLiteral("target_volume")).toDouble())
                < 1e-3 * stats.value(QStringLiteral("target_volume")).toDouble());
    }
    // Without preserving volume alpha is 1.
    const Run plain = cli({QStringLiteral("skin"),
                           data("spec-example.nereid"),
                           QStringLiteral("--no-preserve-volume")});
    QCOMPARE(plain.exitCode, 0);
    QCOMPARE(QJsonDocument::fromJson(plain.out).object().value(QStringLiteral("alpha")).toDouble(),
             1.0);
}

void TestCli::skinUsage()
{
    QTemporaryDir dir;
    QCOMPARE(cli({QStringLiteral("skin"),
                  data("spec-example.nereid"),
                  QStringLiteral("-o"),
                  dir.filePath(QStringLiteral("x.blend"))})
                 .exitCode,
             1);
    QCOMPARE(cli({QStringLiteral("skin"),
                  data("spec-example.nereid"),
                  QStringLiteral("--frames"),
                  QStringLiteral("0:2"),
                  QStringLiteral("-o"),
                  dir.filePath(QStringLiteral("x.obj"))})
                 .exitCode,
             1);
    const QString bad = write(dir, "bad.nereid", "{}");
    QCOMPARE(cli({QStringLiteral("skin"), bad}).exitCode, 2);
}

void TestCli::skinCoarsestResolution_data()
{
    QTest::addColumn<QString>("resolution");
    QTest::addColumn<bool>("noted");
    QTest::newRow("0.1") << QStringLiteral("0.1") << true;
    QTest::newRow("0.3") << QStringLiteral("0.3") << true;
    QTest::newRow("0.5") << QStringLiteral("0.5") << false;
}

// A resolution coarser than the skin can be closed at (skin/skininput.h) is built at the
// coarsest one, with a note on stderr: a closed skin of the right volume, as at 0.5 itself. At
// 0.1 the octopus used to give no skin at all ("watertight": false, 0 faces).
void TestCli::skinCoarsestResolution()
{
    QFETCH(QString, resolution);
    QFETCH(bool, noted);
    const Run run = cli({QStringLiteral("skin"),
                         QStringLiteral(":/creatures/octopus.nereid"),
                         QStringLiteral("--resolution"),
                         resolution});
    QCOMPARE(run.exitCode, 0);
    QCOMPARE(run.err.contains("building at 0.5"), noted);
    const QJsonObject stats = QJsonDocument::fromJson(run.out).object();
    QVERIFY(stats.value(QStringLiteral("watertight")).toBool());
    const double volume = stats.value(QStringLiteral("volume")).toDouble();
    const double target = stats.value(QStringLiteral("target_volume")).toDouble();
    QVERIFY2(std::abs(volume / target - 1) < 1e-3, run.out.constData());
    QCOMPARE(stats.value(QStringLiteral("faces")).toInt(),
             2 * stats.value(QStringLiteral("vertices")).toInt() - 4);
    // Coarser than the command accepts at all: a usage error.
    QCOMPARE(cli({QStringLiteral("skin"),
                  QStringLiteral(":/creatures/octopus.nereid"),
                  QStringLiteral("--resolution"),
                  QStringLiteral("0.05")})
                 .exitCode,
             1);
}

void TestCli::skinFollowsDocumentPreserveVolume()
{
    // "skin": {"preserve_volume": false} in the file turns the alpha search off (spec 3, 6).
    QTemporaryDir dir;
    const QString path = write(dir, "plain.nereid", R"({"format": "nereid", "version": 1,
        "skin": {"preserve_volume": false},
        "balls": [{"id": 0, "radius": 1}, {"id": 1, "parents": [0], "radius": 0.6}]})");
    const Run run = cli({QStringLiteral("skin"), path});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject stats = QJsonDocument::fromJson(run.out).object();
    QCOMPARE(stats.value(QStringLiteral("alpha")).toDouble(), 1.0);
    QVERIFY(stats.value(QStringLiteral("watertight")).toBool());
    // The same balls with the default (preserve) meet the target volume instead.
    const QString preserved = write(dir, "preserved.nereid", R"({"format": "nereid", "version": 1,
        "balls": [{"id": 0, "radius": 1}, {"id": 1, "parents": [0], "radius": 0.6}]})");
    const QJsonObject kept
        = QJsonDocument::fromJson(cli({QStringLiteral("skin"), preserved}).out).object();
    QVERIFY(kept.value(QStringLiteral("alpha")).toDouble() < 1.0);
    QVERIFY(std::abs(kept.value(QStringLiteral("volume")).toDouble()
                     - kept.value(QStringLiteral("target_volume")).toDouble())
            < 1e-3 * kept.value(QStringLiteral("target_volume")).toDouble());
}

// The skin's parallel stages (slabs of ball pivoting among them, forced onto the fish here) must
// give the same mesh byte for byte whether they run on one thread or several.
void TestCli::skinSameOnAnyThreadCount()
{
    QTemporaryDir dir;
    QByteArray meshes[2];
    for (int threads : {1, 2}) {
        const QString out = dir.filePath(QStringLiteral("fish-%1.off").arg(threads));
        const Run run = cli({QStringLiteral("skin"),
                             QStringLiteral(NEREID_CREATURES "/fish.nereid"),
                             QStringLiteral("-o"),
                             out},
                            {{QStringLiteral("NEREID_SKIN_THREADS"), QString::number(threads)},
                             {QStringLiteral("NEREID_SKIN_PIVOT_REGION"), QStringLiteral("1000")}});
        QCOMPARE(run.exitCode, 0);
        QVERIFY(
            QJsonDocument::fromJson(run.out).object().value(QStringLiteral("watertight")).toBool());
        QFile file(out);
        QVERIFY(file.open(QIODevice::ReadOnly));
        meshes[threads - 1] = file.readAll();
    }
    QVERIFY(meshes[0].size() > 1000);
    QVERIFY(meshes[0] == meshes[1]);
}

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
