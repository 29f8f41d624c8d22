// Prints the stages, timings and checks of one skin build: `skinprobe [octopus|FILE.nereid|SEED
// SHAPE N] [resolution] [out.obj]` (a document is posed at frame PROBE_FRAME, default 0; a random
// creature at its second pose of the property tests with PROBE_POSE=1, of their independentRadii
// with PROBE_SPREAD=independent). A diagnostic aid next to the benchmarks; PROBE_XYZN=path
// writes the skin's vertices and normals for compare_open3d.py; PROBE_NEAR=1 lists the mesh
// vertices nearest the worst point of the solid, with the primitives they lie on (PROBE_NEAR=2:
// nearest the worst point of the mesh); PROBE_BALLS=1 prints the balls and links, and the
// primitives near each worst point by their balls (two that share no ball there: a gap or tunnel
// between parts of the creature); PROBE_REPEAT=N builds N times first and prints each build's
// timings; PROBE_ONCE=1 keeps the first verified mesh (no passes that retry for the bounds, as
// the editor's preview). Prints when each provisional mesh came and the pipeline's own stand-off
// of each and of the result.

#include "skin/buildskin.h"
#include "skin/meshchecks.h"
#include "skin/meshexport.h"
#include "skin/poseinput.h"
#include "skin/solid.h"

#include "views/heapreuse.h"

#include "model/documentio.h"
#include "model/kinematics.h"

#include "tests/skin/creatures.h"
#include "tests/skin/skindistance.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace nereid;

namespace {

void printTimings(const SkinMesh &m)
{
    std::printf(
        "ms %.1f estimate %.1f sampling %.1f repulsion %.1f pivoting %.1f closing %.1f refinement "
        "%.1f volume %.1f checks %.1f output %.1f\n",
        m.ms,
        m.timings.estimate,
        m.timings.sampling,
        m.timings.repulsion,
        m.timings.pivoting,
        m.timings.closing,
        m.timings.refinement,
        m.timings.volume,
        m.timings.checks,
        m.timings.output);
}

} // namespace

int main(int argc, char **argv)
{
    keepFreedHeapForReuse(); // as the command line does
    shareHeapAcrossThreads();
    SkinInput in = testing::octopus();
    int arg = 1;
    const std::string first = argc > 1 ? argv[1] : "";
    const bool seed = !first.empty() && std::all_of(first.begin(), first.end(), [](char c) {
        return c >= '0' && c <= '9';
    });
    if (argc > 3 && seed) {
        const auto number = std::strtoull(argv[1], nullptr, 10);
        const char *spread = std::getenv("PROBE_SPREAD");
        auto cr = testing::randomCreature(1000 + number,
                                          testing::CreatureShape(std::atoi(argv[2])),
                                          std::atoi(argv[3]),
                                          spread && std::string(spread) == "independent"
                                              ? testing::RadiusSpread::Independent
                                              : testing::RadiusSpread::NearParent);
        // PROBE_POSE=1: the second pose the property tests skin (the first reposing that
        // succeeds, with their seeds).
        if (std::getenv("PROBE_POSE") && std::atoi(std::getenv("PROBE_POSE")) == 1)
            if (auto other = testing::secondPose(cr, number))
                cr = *other;
        in = *testing::evaluate(cr);
        arg = 4;
    } else if (argc > 1) {
        arg = 2;
        const QString path = QString::fromLocal8Bit(argv[1]);
        if (path.endsWith(QLatin1String(".nereid"))) {
            const LoadResult loaded = loadDocument(path);
            if (!loaded.document) {
                std::fprintf(stderr, "%s\n", qPrintable(loaded.error));
                return 1;
            }
            const BallGraph &graph = loaded.document->graph;
            const char *frame = std::getenv("PROBE_FRAME");
            in = skinInputFromPose(graph, evaluatePose(graph, frame ? std::atof(frame) : 0));
        }
    }
    if (std::getenv("PROBE_BALLS")) {
        for (size_t i = 0; i < in.balls.size(); ++i)
            std::printf("ball %zu (%.4f %.4f %.4f) r %.4f\n",
                        i,
                        in.balls[i].center.x(),
                        in.balls[i].center.y(),
                        in.balls[i].center.z(),
                        in.balls[i].radius);
        for (const auto &[a, b] : in.links)
            std::printf("link %d %d\n", a, b);
    }
    SkinOptions options;
    if (argc > arg)
        options.resolution = std::atof(argv[arg]);
    // PROBE_ONCE=1: the first verified mesh, without the passes that retry for the bounds.
    if (std::getenv("PROBE_ONCE"))
        options.retryForBounds = false;
    if (std::getenv("PROBE_HINT"))
        options.alphaHint = std::atof(std::getenv("PROBE_HINT"));
    // PROBE_REPEAT=N: N builds first, each one's timings (the first in a process against the
    // warm ones), then the build that is probed.
    if (const char *repeat = std::getenv("PROBE_REPEAT"))
        for (int i = 0; i < std::atoi(repeat); ++i)
            printTimings(buildSkin(in, options));
    // Each provisional mesh (one a further pass tries to better) as it comes.
    const SkinMesh m = buildSkin(in, options, nullptr, [](SkinMesh shown) {
        std::printf("provisional at %.1f ms, stand-off %.4f\n", shown.ms, shown.standOff);
    });
    std::vector<Eigen::Vector3d> p;
    std::vector<SkinFace> f;
    meshArrays(m.mesh, &p, &f);
    const auto topo = checkTopology(p.size(), f);
    const auto angles = angleStats(p, f);
    std::printf("balls %zu links %zu samples %d vertices %zu faces %zu\n",
                in.balls.size(),
                in.links.size(),
                m.sampleCount,
                m.mesh.n_vertices(),
                m.mesh.n_faces());
    std::printf("watertight %d boundary %d nmEdges %d nmVertices %d components %d selfX %d\n",
                int(m.watertight),
                topo.boundaryEdges,
                topo.nonManifoldEdges,
                topo.nonManifoldVertices,
                topo.components,
                countSelfIntersections(p, f, 1000));
    std::printf("alpha %.5f volume %.6f target %.6f err %.2e holes %d remeshes %d mends %d "
                "stand-off %.4f\n",
                m.alpha,
                m.volume,
                m.targetVolume,
                m.volume / m.targetVolume - 1,
                m.holesClosed,
                m.remeshes,
                m.mends,
                m.standOff);
    printTimings(m);
    std::printf("min angle %.2f mean %.2f hist", angles.minAngle, angles.meanMinAngle);
    for (int h : angles.histogram)
        std::printf(" %d", h);
    std::printf("\n");
    {
        const SkinSolid solid(in, m.alpha);
        const auto d = testing::skinDistance(solid, p, f);
        std::printf("distance mesh->solid %.4f at %s\n",
                    d.meshToSolid,
                    testing::describePoint(solid, in, d.worstMeshPoint).c_str());
        std::printf("distance solid->mesh %.4f at %s\n",
                    d.solidToMesh,
                    testing::describePoint(solid, in, d.worstSolidPoint).c_str());
        if (std::getenv("PROBE_BALLS")) {
            // The primitives near each worst point, by their balls: where two of them share no
            // ball, the point lies in a gap or tunnel between parts of the creature.
            for (const Eigen::Vector3d &q : {d.worstMeshPoint, d.worstSolidPoint}) {
                std::printf("  near (%.3f %.3f %.3f):", q.x(), q.y(), q.z());
                const double r = solid.localRadius(q);
                for (int prim = 0; prim < solid.primitiveCount(); ++prim) {
                    const double dist = solid.primitiveDistance(prim, q);
                    if (std::abs(dist) < 0.4 * r) {
                        const auto [a, b] = solid.coneBalls(prim);
                        std::printf(" %d-%d (%.2f)", a, b, dist / r);
                    }
                }
                std::printf("\n");
            }
        }
        {
            double deepest = 0;
            size_t at = 0;
            int covered = 0;
            for (size_t i = 0; i < p.size(); ++i) {
                const double r = solid.distance(p[i]) / solid.localRadius(p[i]);
                covered += r < -0.01 ? 1 : 0;
                if (r < deepest) {
                    deepest = r;
                    at = i;
                }
            }
            std::printf("deepest vertex %zu at %.4f local radii; %d vertices deeper than 0.01\n",
                        at,
                        deepest,
                        covered);
        }
        if (const char *probeNear = std::getenv("PROBE_NEAR")) {
            const Eigen::Vector3d at
                = std::atoi(probeNear) == 2 ? d.worstMeshPoint : d.worstSolidPoint;
            std::vector<std::pair<double, size_t>> near;
            for (size_t i = 0; i < p.size(); ++i)
                near.emplace_back((p[i] - at).norm(), i);
            std::sort(near.begin(), near.end());
            for (size_t k = 0; k < std::min<size_t>(near.size(), 12); ++k)
                std::printf("  vertex %zu at %.3f: %s\n",
                            near[k].second,
                            near[k].first,
                            testing::describePoint(solid, in, p[near[k].second]).c_str());
        }
    }
    if (const char *xyzn = std::getenv("PROBE_XYZN")) {
        // The mesh's vertices with their normals, for other tools' reconstructions.
        if (FILE *file = std::fopen(xyzn, "w")) {
            for (auto v : m.mesh.vertices()) {
                const auto &q = m.mesh.point(v);
                const auto &n = m.mesh.normal(v);
                std::fprintf(
                    file, "%.9g %.9g %.9g %.9g %.9g %.9g\n", q[0], q[1], q[2], n[0], n[1], n[2]);
            }
            std::fclose(file);
        }
    }
    if (std::getenv("PROBE_PAIRS")) {
        std::vector<std::pair<int, int>> pairs;
        countSelfIntersections(p, f, 50, &pairs);
        SkinSolid solid(in, m.alpha);
        for (const auto &[i, j] : pairs) {
            for (int g : {i, j}) {
                const Eigen::Vector3d c = (p[size_t(f[size_t(g)][0])] + p[size_t(f[size_t(g)][1])]
                                           + p[size_t(f[size_t(g)][2])])
                                          / 3;
                int prim = -1;
                const double d = solid.distance(c, &prim);
                const auto [a, b] = solid.coneBalls(prim);
                std::printf("  face %d at (%.3f %.3f %.3f) dist %.4f prim %d (%d,%d) r %.3f\n",
                            g,
                            c.x(),
                            c.y(),
                            c.z(),
                            d,
                            prim,
                            a,
                            b,
                            solid.primitiveRadius(prim));
            }
            std::printf("\n");
        }
    }
    if (argc > arg + 1) {
        QString error;
        if (!exportMesh(m.mesh, QString::fromLocal8Bit(argv[arg + 1]), &error))
            std::fprintf(stderr, "%s\n", qPrintable(error));
    }
    return 0;
}
