// fillTriMesh() against OpenMesh's own add_face(): on closed meshes (a tetrahedron, a torus with
// its faces shuffled, the skins of ten random creatures) the halfedges it builds straight from
// the face list must give the same mesh (the same faces in the same corner order, the same faces
// round every vertex, consistent halfedges, no boundary), and on anything else it must be
// add_face() itself.

#include "skin/buildskin.h"
#include "skin/meshchecks.h"
#include "skin/trimeshbuild.h"

#include "tests/skin/creatures.h"
#include "tests/skin/testmeshes.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

using namespace nereid;
using Vec = Eigen::Vector3d;

namespace {

using testing::TestMesh;

// A torus of `rings` x `segments` quads, each cut in two, faces counter-clockwise seen from
// outside; every vertex has six faces.
TestMesh torus(int rings, int segments)
{
    TestMesh m;
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const double u = 2 * std::numbers::pi * r / rings;
            const double v = 2 * std::numbers::pi * s / segments;
            m.points.push_back(
                {(2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u), std::sin(v)});
        }
    const auto at = [&](int r, int s) { return (r % rings) * segments + (s % segments); };
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            m.faces.push_back({at(r, s), at(r + 1, s), at(r + 1, s + 1)});
            m.faces.push_back({at(r, s), at(r + 1, s + 1), at(r, s + 1)});
        }
    return m;
}

// A tetrahedron, outward.
TestMesh tetrahedron()
{
    return {{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}},
            {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}};
}

std::vector<Vec> unitNormals(const TestMesh &m)
{
    std::vector<Vec> n;
    for (const Vec &p : m.points)
        n.push_back(p.normalized());
    return n;
}

// The faces round vertex v, sorted.
std::vector<int> facesAround(const SkinTriMesh &mesh, SkinTriMesh::VertexHandle v)
{
    std::vector<int> out;
    for (auto f = mesh.cvf_iter(v); f.is_valid(); ++f)
        out.push_back(f->idx());
    std::sort(out.begin(), out.end());
    return out;
}

Vec toEigen(const SkinTriMesh::Normal &n)
{
    return {n[0], n[1], n[2]};
}

std::vector<int> cornersOf(const SkinTriMesh &mesh, SkinTriMesh::FaceHandle f)
{
    std::vector<int> out;
    for (auto v = mesh.cfv_iter(f); v.is_valid(); ++v)
        out.push_back(v->idx());
    return out;
}

// fillTriMesh() on closed mesh m, against add_face() on the same arrays.
void compareWithAddFace(const TestMesh &m)
{
    QVERIFY(checkTopology(m.points.size(), m.faces).isClosedManifold());
    const std::vector<Vec> normals = unitNormals(m);
    SkinTriMesh fast, reference;
    QCOMPARE(fillTriMesh(fast, m.points, normals, m.faces, true), m.faces.size());
    QCOMPARE(fillTriMesh(reference, m.points, normals, m.faces, false), m.faces.size());

    QCOMPARE(fast.n_vertices(), reference.n_vertices());
    QCOMPARE(fast.n_faces(), reference.n_faces());
    QCOMPARE(fast.n_edges(), reference.n_edges());
    QCOMPARE(fast.n_edges(), m.faces.size() * 3 / 2);
    for (auto f : fast.faces()) {
        const auto corners = cornersOf(fast, f);
        const SkinFace &given = m.faces[size_t(f.idx())];
        QCOMPARE(corners, (std::vector<int>{given[0], given[1], given[2]}));
        QCOMPARE(corners, cornersOf(reference, reference.face_handle(f.idx())));
        QVERIFY(
            (toEigen(fast.normal(f)) - toEigen(reference.normal(reference.face_handle(f.idx()))))
                .norm()
            < 1e-12);
    }
    for (auto v : fast.vertices()) {
        QCOMPARE(toEigen(fast.normal(v)), normals[size_t(v.idx())]);
        if (reference.is_isolated(reference.vertex_handle(v.idx()))) {
            QVERIFY(fast.is_isolated(v)); // a vertex no face uses (the skin's collapses leave some)
            continue;
        }
        QVERIFY(!fast.is_boundary(v));
        QCOMPARE(facesAround(fast, v), facesAround(reference, reference.vertex_handle(v.idx())));
    }
    for (auto h : fast.halfedges()) {
        QVERIFY(fast.face_handle(h).is_valid());
        QCOMPARE(fast.next_halfedge_handle(fast.prev_halfedge_handle(h)), h);
        QCOMPARE(fast.to_vertex_handle(fast.opposite_halfedge_handle(h)),
                 fast.from_vertex_handle(h));
        QCOMPARE(fast.to_vertex_handle(h), fast.from_vertex_handle(fast.next_halfedge_handle(h)));
    }
}

} // namespace

class TestTriMeshBuild : public QObject
{
    Q_OBJECT

private slots:
    // Closed meshes, some with their faces shuffled (so edges are met in any order).
    void matchesAddFace_data()
    {
        QTest::addColumn<int>("shape"); // 0 tetrahedron, 1 torus
        QTest::addColumn<int>("shuffle");
        QTest::newRow("tetrahedron") << 0 << 0;
        QTest::newRow("torus") << 1 << 0;
        QTest::newRow("torus, shuffled 1") << 1 << 1;
        QTest::newRow("torus, shuffled 2") << 1 << 2;
    }
    void matchesAddFace()
    {
        QFETCH(int, shape);
        QFETCH(int, shuffle);
        TestMesh m = shape == 0 ? tetrahedron() : torus(9, 14);
        if (shuffle) {
            std::mt19937 random(static_cast<unsigned>(shuffle));
            std::shuffle(m.faces.begin(), m.faces.end(), random);
            for (SkinFace &f : m.faces) // the same triangle from another corner
                std::rotate(f.begin(), f.begin() + random() % 3, f.end());
        }
        compareWithAddFace(m);
    }

    // The skins of random creatures, as buildSkin() gives them.
    void matchesAddFaceOnSkins_data()
    {
        QTest::addColumn<int>("seed");
        for (int seed = 1; seed <= 10; ++seed)
            QTest::addRow("creature %d", seed) << seed;
    }
    void matchesAddFaceOnSkins()
    {
        QFETCH(int, seed);
        const auto in = testing::evaluate(testing::randomCreature(
            std::uint64_t(700 + seed), testing::CreatureShape(seed % 4), 4 + seed));
        QVERIFY(in.has_value());
        SkinOptions options;
        options.resolution = 0.6;
        const SkinMesh skin = buildSkin(*in, options);
        QVERIFY(skin.watertight);
        TestMesh m;
        meshArrays(skin.mesh, &m.points, &m.faces);
        compareWithAddFace(m);
    }

    // An open mesh (a torus with two faces taken out) and a non-manifold one (a tetrahedron's
    // face given twice) go through add_face(), which refuses the repeated face.
    void addsOtherMeshesFaceByFace()
    {
        TestMesh open = torus(6, 8);
        open.faces.erase(open.faces.begin() + 3, open.faces.begin() + 5);
        SkinTriMesh mesh;
        QCOMPARE(fillTriMesh(mesh, open.points, unitNormals(open), open.faces, false),
                 open.faces.size());
        QCOMPARE(mesh.n_faces(), open.faces.size());
        int boundary = 0;
        for (auto h : mesh.halfedges())
            boundary += mesh.is_boundary(h) ? 1 : 0;
        QCOMPARE(boundary, 4); // the hole of two faces: a loop of four edges

        TestMesh doubled = tetrahedron();
        doubled.faces.push_back(doubled.faces.front());
        SkinTriMesh refused;
        QCOMPARE(fillTriMesh(refused, doubled.points, unitNormals(doubled), doubled.faces, false),
                 doubled.faces.size() - 1);
    }
};

QTEST_GUILESS_MAIN(TestTriMeshBuild)
#include "tst_trimeshbuild.moc"
