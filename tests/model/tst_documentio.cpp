// Document format of spec section 3: one bad file per validation rule, round trips, unknown
// members, atomic saving.
#include "model/documentio.h"
#include "model/jsonparser.h"
#include "model/kinematics.h"
#include "tests/support/randomcreature.h"

#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

#include <bit>
#include <charconv>
#include <random>

using namespace nereid;

namespace {

/// A valid document whose balls are \a balls (JSON array items).
QByteArray withBalls(const QByteArray &balls, const QByteArray &extra = {})
{
    return R"({"format": "nereid", "version": 1, "fps": 24, "frames": [0, 48], )" + extra
           + R"("balls": [)" + balls + "]}";
}

const QByteArray kRoot = R"({"id": 0, "radius": 1})";

} // namespace

class TestDocumentIo : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void refusesBadFiles_data();
    void refusesBadFiles();
    void acceptsGoodFiles_data();
    void acceptsGoodFiles();
    void defaults();
    void roundTripIsByteStable_data();
    void roundTripIsByteStable();
    void keepsUnknownMembers();
    void failedSaveKeepsOldFile();
    void loadsBuiltInOctopus();
    void readsNumbersExactly();
};

void TestDocumentIo::refusesBadFiles_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("message");

    QTest::newRow("not JSON") << QByteArray("{\"format\": \"nereid\",\n  \"version\": }")
                              << QStringLiteral(
                                     "line 2, column 14: not valid JSON (unexpected character)");
    QTest::newRow("not an object")
        << QByteArray("[1, 2]") << QStringLiteral("a document is a JSON object");
    QTest::newRow("wrong format") << QByteArray(R"({"format": "blender", "version": 1})")
                                  << QStringLiteral(
                                         "format: expected \"nereid\", found \"blender\"");
    QTest::newRow("missing format")
        << QByteArray(R"({"version": 1})") << QStringLiteral("format: missing");
    QTest::newRow("newer version") << QByteArray(R"({"format": "nereid", "version": 2})")
                                   << QStringLiteral("version: version 2 is newer");
    QTest::newRow("version not a number")
        << QByteArray(R"({"format": "nereid", "version": "1"})")
        << QStringLiteral("version: expected a number, found a string");
    QTest::newRow("balls not an array")
        << QByteArray(R"({"format": "nereid", "version": 1, "balls": {}})")
        << QStringLiteral("balls: expected an array, found an object");
    QTest::newRow("missing id") << withBalls(R"({"radius": 1})")
                                << QStringLiteral("balls[0]: every ball needs an \"id\"");
    QTest::newRow("negative id") << withBalls(R"({"id": -1, "radius": 1})")
                                 << QStringLiteral("balls[0].id: expected a whole number");
    QTest::newRow("fractional id") << withBalls(R"({"id": 1.5, "radius": 1})")
                                   << QStringLiteral("balls[0].id: expected a whole number");
    QTest::newRow("duplicate id") << withBalls(kRoot + R"(, {"id": 0, "radius": 1})")
                                  << QStringLiteral(
                                         "balls[1].id: id 0 is already used by balls[0]");
    QTest::newRow("unknown parent")
        << withBalls(kRoot + R"(, {"id": 1, "radius": 1}, {"id": 2, "radius": 1},)"
                     + R"({"id": 3, "parents": [0, 42], "radius": 1})")
        << QStringLiteral("balls[3].parents[1]: no ball has id 42");
    QTest::newRow("same parent twice")
        << withBalls(kRoot + R"(, {"id": 1, "parents": [0, 0], "radius": 1})")
        << QStringLiteral("balls[1].parents[1]: ball 0 is already listed as parents[0]");
    QTest::newRow("own parent") << withBalls(R"({"id": 5, "parents": [5], "radius": 1})")
                                << QStringLiteral("balls[0].parents[0]: ball 5 cannot be its own");
    QTest::newRow("cycle") << withBalls(kRoot + R"(, {"id": 1, "parents": [2], "radius": 1},)"
                                        + R"({"id": 2, "parents": [1], "radius": 1})")
                           << QStringLiteral(
                                  "balls[1].parents: the parents form a cycle: 1 → 2 → 1");
    QTest::newRow("four parents")
        << withBalls(kRoot + R"(, {"id": 1, "parents": [0, 2, 3, 4], "radius": 1})")
        << QStringLiteral("balls[1].parents: a ball has at most 3 parents, found 4");
    QTest::newRow("missing radius")
        << withBalls(R"({"id": 0})") << QStringLiteral("balls[0]: every ball needs a \"radius\"");
    QTest::newRow("zero radius") << withBalls(R"({"id": 0, "radius": 0})")
                                 << QStringLiteral(
                                        "balls[0].radius: a radius must be greater than 0");
    QTest::newRow("negative radius key")
        << withBalls(R"({"id": 0, "radius": {"keys": [{"frame": 0, "value": 1}, )"
                     R"({"frame": 5, "value": -1}]}})")
        << QStringLiteral("balls[0].radius.keys[1].value: a radius must be greater than 0");
    QTest::newRow("non-finite number") << withBalls(R"({"id": 0, "radius": 1e999})")
                                       << QStringLiteral("balls[0].radius: not a finite number");
    QTest::newRow("unsorted keys")
        << withBalls(kRoot + R"(, {"id": 1, "parents": [0], "radius": 1, "theta1": {"keys": [)"
                     + R"({"frame": 10, "value": 1}, {"frame": 5, "value": 2}]}})")
        << QStringLiteral("balls[1].theta1.keys[1].frame: keys must be in increasing frame order");
    QTest::newRow("duplicate key frames")
        << withBalls(kRoot + R"(, {"id": 1, "parents": [0], "radius": 1, "theta2": {"keys": [)"
                     + R"({"frame": 5, "value": 1}, {"frame": 5, "value": 2}]}})")
        << QStringLiteral("balls[1].theta2.keys[1].frame: keys must be in increasing frame order");
    QTest::newRow("unknown interpolation")
        << withBalls(kRoot + R"(, {"id": 1, "parents": [0], "radius": 1, "theta2": {"keys": [)"
                     + R"({"frame": 5, "value": 1, "interp": "smooth"}]}})")
        << QStringLiteral("balls[1].theta2.keys[0].interp: unknown interpolation \"smooth\"");
    QTest::newRow("unknown handle type")
        << withBalls(kRoot + R"(, {"id": 1, "parents": [0], "radius": 1, "theta2": {"keys": [)"
                     + R"({"frame": 5, "value": 1, "handles": "magic"}]}})")
        << QStringLiteral("balls[1].theta2.keys[0].handles: unknown handle type \"magic\"");
    QTest::newRow("unknown extrapolation")
        << withBalls(kRoot + R"(, {"id": 1, "parents": [0], "radius": 1, "theta2": {"keys": [)"
                     + R"({"frame": 5, "value": 1}], "extrapolation": "bounce"}})")
        << QStringLiteral("balls[1].theta2.extrapolation: unknown extrapolation \"bounce\"");
    QTest::newRow("no keys")
        << withBalls(kRoot + R"(, {"id": 1, "parents": [0], "radius": 1, "theta2": {"keys": []}})")
        << QStringLiteral("balls[1].theta2.keys: an animated channel needs at least one key");
    QTest::newRow("foreign DOF") << withBalls(
        kRoot + R"(, {"id": 1, "parents": [0], "radius": 1, "phi": 30})")
                                 << QStringLiteral("balls[1].phi: a Ball1 has no phi");
    QTest::newRow("translation on a Ball1")
        << withBalls(kRoot + R"(, {"id": 1, "parents": [0], "radius": 1, "translation": [0,0,0]})")
        << QStringLiteral("balls[1].translation: a Ball1 has no translation");
    QTest::newRow("side on a root") << withBalls(R"({"id": 0, "radius": 1, "side": 1})")
                                    << QStringLiteral("balls[0].side: a Ball0 has no side");
    QTest::newRow("bad side") << withBalls(
        kRoot + R"(, {"id": 1, "parents": [0], "radius": 1}, )"
        + R"({"id": 2, "parents": [1, 0], "radius": 1}, )"
        + R"({"id": 3, "parents": [2, 1, 0], "radius": 1, "side": 0})")
                              << QStringLiteral("balls[3].side: side must be 1 or -1, found 0");
    QTest::newRow("wrong type theta")
        << withBalls(kRoot + R"(, {"id": 1, "parents": [0], "radius": 1, "theta1": "ninety"})")
        << QStringLiteral("balls[1].theta1: expected a number or an "
                          "animated channel object, found a string");
    QTest::newRow("wrong type name") << withBalls(R"({"id": 0, "name": 7, "radius": 1})")
                                     << QStringLiteral("balls[0].name: expected a string");
    QTest::newRow("short translation")
        << withBalls(R"({"id": 0, "radius": 1, "translation": [1, 2]})")
        << QStringLiteral("balls[0].translation: a translation is [x, y, z]");
    QTest::newRow("zero quaternion")
        << withBalls(R"({"id": 0, "radius": 1, "rotation": [0, 0, 0, 0]})")
        << QStringLiteral("balls[0].rotation: a rotation quaternion must not be zero");
    QTest::newRow("bad handle") << withBalls(
        kRoot + R"(, {"id": 1, "parents": [0], "radius": 1, "theta2": {"keys": [)"
        + R"({"frame": 5, "value": 1, "handles": "free", "left": [1]}]}})")
                                << QStringLiteral("balls[1].theta2.keys[0].left: a handle is");
    QTest::newRow("key without value") << withBalls(
        kRoot + R"(, {"id": 1, "parents": [0], "radius": 1, "theta2": {"keys": [{"frame": 5}]}})")
                                       << QStringLiteral("balls[1].theta2.keys[0]: a key needs a "
                                                         "\"value\"");
    QTest::newRow("bad fps") << withBalls(kRoot).replace("\"fps\": 24", "\"fps\": 0")
                             << QStringLiteral("fps: must be greater than 0");
    QTest::newRow("bad frames") << withBalls(kRoot).replace("[0, 48]", "[48, 0]")
                                << QStringLiteral("frames: the last frame comes before the first");
    QTest::newRow("bad preserve_volume")
        << withBalls(kRoot, R"("skin": {"preserve_volume": 1}, )")
        << QStringLiteral("skin.preserve_volume: expected true or false, found a number");
}

void TestDocumentIo::refusesBadFiles()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, message);
    const LoadResult result = parseDocument(json);
    QVERIFY2(!result.document, "a bad file was loaded");
    QVERIFY2(result.error.startsWith(message),
             qPrintable(QStringLiteral("got \"%1\", expected it to start with \"%2\"")
                            .arg(result.error, message)));
}

void TestDocumentIo::acceptsGoodFiles_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<int>("balls");
    QTest::newRow("empty") << QByteArray(R"({"format": "nereid", "version": 1})") << 0;
    QTest::newRow("parents listed after children")
        << withBalls(R"({"id": 1, "parents": [0], "radius": 1}, {"id": 0, "radius": 2})") << 2;
    QTest::newRow("animated translation (per axis)") << withBalls(
        R"({"id": 0, "radius": 1, "translation": [{"keys": [{"frame": 0, "value": 1}]}, 0, 0]})")
                                                     << 1;
    QTest::newRow("animated translation (vector keys)") << withBalls(
        R"({"id": 0, "radius": 1, "translation": {"keys": [{"frame": 0, "value": [1, 2, 3]}, {"frame": 9, "value": [3, 2, 1]}]}})")
                                                        << 1;
    QTest::newRow("animated rotation") << withBalls(
        R"({"id": 0, "radius": 1, "rotation": {"keys": [{"frame": 0, "value": [1, 0, 0, 0]}, {"frame": 9, "value": [0, 0, 0, 1], "interp": "catmull-rom"}], "extrapolation": "cycle"}})")
                                       << 1;
    QTest::newRow("side -1") << withBalls(
        kRoot + R"(, {"id": 1, "parents": [0], "radius": 1}, )"
        + R"({"id": 2, "parents": [1, 0], "radius": 1}, )"
        + R"({"id": 3, "parents": [2, 1, 0], "radius": 1, "side": -1})")
                             << 4;
}

void TestDocumentIo::acceptsGoodFiles()
{
    QFETCH(QByteArray, json);
    QFETCH(int, balls);
    const LoadResult result = parseDocument(json);
    QVERIFY2(result.document, qPrintable(result.error));
    QCOMPARE(result.document->graph.size(), balls);
}

void TestDocumentIo::defaults()
{
    const LoadResult result = parseDocument(withBalls(
        kRoot
        + R"(, {"id": 1, "parents": [0], "radius": 0.5}, {"id": 2, "parents": [1, 0], "radius": 0.5}, {"id": 3, "parents": [2, 1, 0], "radius": 0.2})"));
    QVERIFY2(result.document, qPrintable(result.error));
    const BallGraph &graph = result.document->graph;
    const Ball &rootBall = *graph.find(0);
    QCOMPARE(rootBall.translation[0].staticValue(), 0.0);
    QVERIFY(rootBall.rotation.staticValue().isApprox(Eigen::Quaterniond::Identity()));
    QCOMPARE(graph.find(1)->theta1.staticValue(), 0.0);
    QCOMPARE(graph.find(2)->phi.staticValue(), 0.0);
    QCOMPARE(graph.find(3)->side, 1);
    QVERIFY(result.document->preserveVolume);
}

void TestDocumentIo::roundTripIsByteStable_data()
{
    QTest::addColumn<quint32>("seed");
    for (quint32 seed = 1; seed <= 25; ++seed)
        QTest::newRow(qPrintable(QStringLiteral("seed %1").arg(seed))) << seed;
}

void TestDocumentIo::roundTripIsByteStable()
{
    QFETCH(quint32, seed);
    DocumentData document;
    document.name = QStringLiteral("creature \"%1\" — ünïcode\n").arg(seed);
    document.fps = 30;
    document.lastFrame = 96.5;
    document.graph = test::randomGraph(seed, {60, true, 0.1, 2.0});
    const QByteArray first = serializeDocument(document);
    const LoadResult loaded = parseDocument(first);
    QVERIFY2(loaded.document, qPrintable(loaded.error));
    const QByteArray second = serializeDocument(*loaded.document);
    QCOMPARE(second, first);
    // And the loaded model is the same model: the same pose at a few frames.
    for (double frame : {0.0, 7.5, 40.0}) {
        const Pose a = evaluatePose(document.graph, frame);
        const Pose b = evaluatePose(loaded.document->graph, frame);
        for (int slot : document.graph.order()) {
            const int id = document.graph.atSlot(slot).id;
            QVERIFY((a.centers[slot] - b.centers[loaded.document->graph.slotOf(id)]).norm()
                    < 1e-12);
        }
    }
}

void TestDocumentIo::keepsUnknownMembers()
{
    const QByteArray json = withBalls(
        R"({"id": 0, "radius": 1, "colour": "#ff8800", "tags": ["fin", {"a": 1}]})",
        R"("author": {"name": "Ada"}, "skin": {"preserve_volume": false, "smoothing": 2}, )");
    const LoadResult loaded = parseDocument(json);
    QVERIFY2(loaded.document, qPrintable(loaded.error));
    const QByteArray saved = serializeDocument(*loaded.document);
    const LoadResult again = parseDocument(saved);
    QVERIFY2(again.document, qPrintable(again.error));
    QCOMPARE(again.document->unknownMembers.value(QStringLiteral("author"))
                 .toObject()
                 .value(QStringLiteral("name"))
                 .toString(),
             QStringLiteral("Ada"));
    QCOMPARE(again.document->skinUnknownMembers.value(QStringLiteral("smoothing")).toInt(), 2);
    QVERIFY(!again.document->preserveVolume);
    const Ball &ball = *again.document->graph.find(0);
    QCOMPARE(ball.unknownMembers.value(QStringLiteral("colour")).toString(),
             QStringLiteral("#ff8800"));
    QCOMPARE(ball.unknownMembers.value(QStringLiteral("tags")).toArray().size(), 2);
    QCOMPARE(serializeDocument(*again.document), saved);
}

void TestDocumentIo::failedSaveKeepsOldFile()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("old.nereid"));
    DocumentData document;
    document.graph = test::randomGraph(3, {10, false, 0.5, 1.0});
    QString error;
    QVERIFY2(saveDocument(document, path, &error), qPrintable(error));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray before = file.readAll();
    file.close();

    // A save into a folder that does not exist fails with a message and writes nothing.
    QVERIFY(!saveDocument(document, dir.filePath(QStringLiteral("missing/x.nereid")), &error));
    QVERIFY(error.contains(QStringLiteral("missing/x.nereid")));

    // A save over a read-only folder fails too, and the old file stays as it was.
    QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::ExeOwner);
    document.name = QStringLiteral("changed");
    const bool saved = saveDocument(document, path, &error);
    QFile::setPermissions(dir.path(),
                          QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    QVERIFY(file.open(QIODevice::ReadOnly));
    if (!saved)
        QCOMPARE(file.readAll(), before);
    else // root ignores folder permissions; the save then succeeded as a whole
        QVERIFY(parseDocument(file.readAll()).document->name == QStringLiteral("changed"));
}

void TestDocumentIo::loadsBuiltInOctopus()
{
    const LoadResult loaded = loadDocument(QStringLiteral(":/creatures/octopus.nereid"));
    QVERIFY2(loaded.document, qPrintable(loaded.error));
    QVERIFY(loaded.document->graph.size() >= 8 * 10 + 3);
    const LoadResult missing = loadDocument(QStringLiteral("/no/such/file.nereid"));
    QVERIFY(!missing.document);
    QVERIFY(missing.error.contains(QStringLiteral("/no/such/file.nereid")));
}

QTEST_GUILESS_MAIN(TestDocumentIo)
void TestDocumentIo::readsNumbersExactly()
{
    // Every spelling the parser may meet, each against the correctly rounded from_chars.
    std::vector<std::string> spellings{"0",
                                       "-0",
                                       "-0.0",
                                       "0.1",
                                       "0.30000000000000004",
                                       "9007199254740992",
                                       "9007199254740993",
                                       "18446744073709551617",
                                       "123456789012345678901234567890",
                                       "0.0000000000000000000000123",
                                       "1.7976931348623157e308",
                                       "5e-324",
                                       "1E22",
                                       "2.5e-3",
                                       "-48"};
    std::mt19937_64 random(11);
    for (int i = 0; i < 20000; ++i) {
        // Random bit patterns (finite ones) in their shortest form, and short decimals.
        const double bits = std::bit_cast<double>(random());
        const double value = std::isfinite(bits)
                                 ? bits
                                 : std::uniform_real_distribution<double>(-200, 200)(random);
        char buffer[64];
        const auto shortest = std::to_chars(buffer, buffer + sizeof buffer, value);
        spellings.emplace_back(buffer, shortest.ptr);
        const auto fixed
            = std::to_chars(buffer,
                            buffer + sizeof buffer,
                            std::uniform_real_distribution<double>(-1000, 1000)(random),
                            std::chars_format::fixed,
                            static_cast<int>(random() % 18));
        spellings.emplace_back(buffer, fixed.ptr);
    }
    for (const std::string &spelling : spellings) {
        double expected = 0;
        std::from_chars(spelling.data(), spelling.data() + spelling.size(), expected);
        QString error;
        const std::optional<JsonTree> tree
            = parseJson(QByteArray::fromStdString("[" + spelling + "]"), &error);
        QVERIFY2(tree, qPrintable(error));
        const double parsed = tree->root()[0].toDouble();
        QVERIFY2(std::bit_cast<std::uint64_t>(parsed) == std::bit_cast<std::uint64_t>(expected),
                 spelling.c_str());
    }
}

#include "tst_documentio.moc"
