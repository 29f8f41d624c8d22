#include "model/document.h"
#include "model/documentio.h"
#include "model/edits.h"
#include "skin/skinmesh.h"
#include "views/liveskin.h"

#include <QSignalSpy>
#include <QTest>

#include <cmath>

using namespace nereid;

/// The live skin follows the document's preserve_volume: built with it from the start, rebuilt
/// when a command (or its undo) changes it. It shows a provisional mesh while the build samples
/// again for a closer one.
class TestLiveSkin : public QObject
{
    Q_OBJECT

private slots:
    void followsPreserveVolume_data();
    void followsPreserveVolume();
    void showsProvisionalMesh();
    void previewsDuringBursts_data();
    void previewsDuringBursts();
};

namespace {

/// A short bent chain: quick to skin.
DocumentData chain(bool preserveVolume)
{
    DocumentData data;
    data.preserveVolume = preserveVolume;
    std::vector<Ball> balls;
    Ball root;
    root.id = 0;
    balls.push_back(root);
    for (int i = 1; i <= 3; ++i) {
        Ball b;
        b.id = i;
        b.parents = {i - 1};
        b.radius = Channel(1.0 - 0.15 * i);
        b.theta2 = Channel(20.0);
        balls.push_back(b);
    }
    data.graph = BallGraph(balls);
    return data;
}

/// Whether \a skin's newest mesh is what \a preserve asks for: the volume of the balls (within
/// the spec's 0.1%), or the balls wrapped at full size (alpha 1, more volume than the balls).
bool matches(const LiveSkin &skin, bool preserve, QString *why)
{
    const auto mesh = skin.mesh();
    if (!mesh) {
        *why = QStringLiteral("no mesh");
        return false;
    }
    const double ratio = mesh->volume / mesh->targetVolume;
    *why = QStringLiteral("alpha %1, volume %2 of the target, watertight %3")
               .arg(mesh->alpha)
               .arg(ratio)
               .arg(mesh->watertight);
    if (!mesh->watertight || skin.meshPreservesVolume() != preserve)
        return false;
    if (preserve)
        return std::abs(ratio - 1) < 1e-3 && mesh->alpha < 1;
    return mesh->alpha == 1.0 && ratio > 1.01;
}

} // namespace

void TestLiveSkin::followsPreserveVolume_data()
{
    QTest::addColumn<bool>("preserve");
    QTest::newRow("file preserves volume") << true;
    QTest::newRow("file does not") << false;
}

void TestLiveSkin::followsPreserveVolume()
{
    QFETCH(bool, preserve);
    Document document(chain(preserve));
    QCOMPARE(document.preserveVolume(), preserve);
    LiveSkin skin;
    skin.setDocument(&document);
    skin.setEnabled(true);
    QString why;
    QTRY_VERIFY_WITH_TIMEOUT(skin.isUpToDate(), 60000);
    QVERIFY2(matches(skin, preserve, &why), qPrintable(why));

    // A command flips the setting: the shown skin is stale at once, and rebuilt to match.
    QSignalSpy changed(&document, &Document::preserveVolumeChanged);
    document.setPreserveVolume(!preserve);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(document.undoStack()->count(), 1);
    QVERIFY(document.isModified());
    QVERIFY(!skin.isUpToDate());
    QTRY_VERIFY_WITH_TIMEOUT(skin.isUpToDate(), 60000);
    QVERIFY2(matches(skin, !preserve, &why), qPrintable(why));
    QCOMPARE(document.toData().preserveVolume, !preserve);

    // Undo brings the first skin back.
    document.undoStack()->undo();
    QCOMPARE(document.preserveVolume(), preserve);
    QVERIFY(!skin.isUpToDate());
    QTRY_VERIFY_WITH_TIMEOUT(skin.isUpToDate(), 60000);
    QVERIFY2(matches(skin, preserve, &why), qPrintable(why));

    // Replacing the document with one of the other setting rebuilds too.
    document.reset(chain(!preserve));
    QVERIFY(!skin.isUpToDate());
    QTRY_VERIFY_WITH_TIMEOUT(skin.isUpToDate(), 60000);
    QVERIFY2(matches(skin, !preserve, &why), qPrintable(why));
}

void TestLiveSkin::showsProvisionalMesh()
{
    // Frame 9 of the jellyfish, from scratch: its first meshes stand off the solid by more than
    // 5% of the local radius between two rim cones, so the build samples again.
    const LoadResult loaded = loadDocument(QStringLiteral(":/creatures/jellyfish.nereid"));
    QVERIFY2(loaded.document, qPrintable(loaded.error));
    Document document(*loaded.document);
    document.setFrame(9);
    LiveSkin skin;
    // At each skinReady: whether the mesh shown is provisional, whether the skin is up to date,
    // and the status line.
    struct Shown
    {
        bool provisional, upToDate;
        QString summary;
    };
    std::vector<Shown> shown;
    connect(&skin, &LiveSkin::skinReady, this, [&](const auto &, const QString &summary) {
        shown.push_back({skin.mesh()->provisional, skin.isUpToDate(), summary});
    });
    skin.setDocument(&document);
    skin.setEnabled(true);
    QTRY_VERIFY_WITH_TIMEOUT(skin.isUpToDate(), 120000);
    QVERIFY2(shown.size() >= 2,
             "frame 9 of the jellyfish no longer needs another pass: take a frame that does "
             "(tests/bench/skin/frame_sweep.sh lists the frames that miss the bound)");
    for (size_t i = 0; i + 1 < shown.size(); ++i) {
        QVERIFY(shown[i].provisional);
        QVERIFY(!shown[i].upToDate);
        QVERIFY2(shown[i].summary.contains(QStringLiteral("sampling again for a closer fit")),
                 qPrintable(shown[i].summary));
    }
    QVERIFY(!shown.back().provisional);
    QVERIFY(shown.back().upToDate);
    QVERIFY2(!shown.back().summary.contains(QStringLiteral("sampling again")),
             qPrintable(shown.back().summary));
    QVERIFY2(shown.back().summary.contains(QStringLiteral("watertight, volume")),
             qPrintable(shown.back().summary));
    QVERIFY2(shown.back().summary.contains(QStringLiteral("deviation ≤ ")),
             qPrintable(shown.back().summary));
}

void TestLiveSkin::previewsDuringBursts_data()
{
    QTest::addColumn<bool>("previews");
    QTest::newRow("previews while editing") << true;
    QTest::newRow("every skin in full") << false;
}

// Pose changes in quick succession (a drag) get previews at the coarser resolution, with their
// first verified mesh; the full skin follows once the pose rests, and only it counts as up to
// date. With previews off, every skin is built in full.
void TestLiveSkin::previewsDuringBursts()
{
    QFETCH(bool, previews);
    Document document(chain(true));
    LiveSkin skin;
    skin.setPreviewWhileEditing(previews);
    QCOMPARE(skin.previewsWhileEditing(), previews);
    // Time for the last preview to come, even under the sanitizers, before the full skin is
    // asked for (which would cancel it).
    skin.setSettleMs(2000);
    std::vector<std::shared_ptr<const SkinMesh>> shown;
    connect(&skin, &LiveSkin::skinReady, this, [&](const auto &, const QString &summary) {
        shown.push_back(skin.mesh());
        QCOMPARE(summary.startsWith(QStringLiteral("Skin preview: ")), skin.mesh()->resolution < 1);
    });
    skin.setDocument(&document);
    skin.setEnabled(true);
    QTRY_VERIFY_WITH_TIMEOUT(skin.isUpToDate(), 60000);
    QCOMPARE(skin.mesh()->resolution, 1.0); // a single change is built in full
    const size_t first = shown.size();

    // A drag: a change every 20 ms, waiting each time for the skin asked for (a preview, while
    // they keep coming).
    double theta = 20;
    for (int step = 0; step < 6; ++step) {
        theta += 2;
        QVERIFY(!document.perform(
            setDof(document.scene(), 1, Dof::Theta2, theta, false), QStringLiteral("Drag"), 7));
        QVERIFY(!skin.isUpToDate());
        QTest::qWait(20);
    }
    QTRY_VERIFY_WITH_TIMEOUT(skin.isUpToDate(), 60000);
    const auto full = skin.mesh();
    QCOMPARE(full->resolution, 1.0);
    QVERIFY(full->watertight);
    int previewCount = 0;
    for (size_t i = first; i < shown.size(); ++i)
        if (shown[i]->resolution < 1) {
            ++previewCount;
            QCOMPARE(shown[i]->resolution, LiveSkin::kPreviewResolution);
            QVERIFY(shown[i]->watertight);
            QVERIFY(shown[i]->mesh.n_faces() < full->mesh.n_faces()); // coarser
            QVERIFY(i + 1 < shown.size());                            // and not the last
        }
    if (previews)
        QVERIFY(previewCount >= 1);
    else
        QCOMPARE(previewCount, 0);
}

QTEST_MAIN(TestLiveSkin)
#include "tst_liveskin.moc"
