// Benchmarks of the skin on the octopus (about 100 balls) at the default resolution: each stage
// separately and buildSkin end to end; and each built-in creature (resources/creatures, at frame
// 0) end to end, with its stages' times as counters. Peak resident memory is a counter too.
// Run: build/<dir>/tests/bench/skin/bench_skin --benchmark_min_time=2

#include "skin/ballpivoting.h"
#include "skin/buildskin.h"
#include "skin/holeclosing.h"
#include "skin/meshchecks.h"
#include "skin/meshrefine.h"
#include "skin/meshverify.h"
#include "skin/pointindex.h"
#include "skin/repulsion.h"
#include "skin/sampling.h"
#include "skin/solid.h"
#include "skin/solidvolume.h"
#include "skin/standoff.h"
#include "skin/volumesearch.h"

#include "model/documentio.h"
#include "model/kinematics.h"
#include "skin/poseinput.h"
#include "tests/skin/creatures.h"
#include "views/heapreuse.h"
#include "views/liveskin.h"

#include <benchmark/benchmark.h>

#include <QtGlobal>

#include <sys/resource.h>

#include <map>
#include <string>

using namespace nereid;

namespace {

constexpr double kOctopusAlpha = 0.8286; // what the volume search finds for testing::octopus()

double peakMegabytes()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024.0;
}

// What a build made (faces, watertight, volume error), the peak memory so far and the stages'
// times in milliseconds, as counters.
void buildCounters(benchmark::State &state, const SkinMesh &last)
{
    state.counters["faces"] = double(last.mesh.n_faces());
    state.counters["watertight"] = last.watertight ? 1 : 0;
    state.counters["volume_error_ppm"] = 1e6 * (last.volume / last.targetVolume - 1);
    state.counters["peak_MB"] = peakMegabytes();
    state.counters["sampling_ms"] = last.timings.sampling;
    state.counters["repulsion_ms"] = last.timings.repulsion;
    state.counters["pivoting_ms"] = last.timings.pivoting;
    state.counters["closing_ms"] = last.timings.closing;
    state.counters["refinement_ms"] = last.timings.refinement;
    state.counters["volume_ms"] = last.timings.volume;
    state.counters["checks_ms"] = last.timings.checks;
    state.counters["output_ms"] = last.timings.output;
}

struct Prepared
{
    SkinInput input = testing::octopus();
    SkinSolid solid{input, kOctopusAlpha};
    std::vector<SkinSample> samples;
    std::vector<Eigen::Vector3d> points; // the samples' positions
    std::vector<SkinFace> faces;
    std::vector<SkinFace> closed;
    std::vector<Eigen::Vector3d> closedPoints; // the samples' positions, after closing
    // The finished skin (what the final checks see).
    std::vector<Eigen::Vector3d> finalPoints;
    std::vector<SkinFace> finalFaces;
    Prepared()
    {
        SkinOptions options;
        options.alphaHint = kOctopusAlpha;
        meshArrays(buildSkin(input, options).mesh, &finalPoints, &finalFaces);
        samples = sampleSurface(solid, 1.0);
        relaxSamples(solid, samples, kRepulsionRounds);
        for (const auto &s : samples)
            points.push_back(s.position);
        faces = pivotBall(samples, points, pivotNeighbours(samples, points, 1.3), solid, 1.3);
        closed = faces;
        closedPoints = points;
        closeHoles(closedPoints, closed);
    }
};

const Prepared &prepared()
{
    static const Prepared p;
    return p;
}

void BM_Sampling(benchmark::State &state)
{
    const Prepared &p = prepared();
    for (auto _ : state) {
        auto samples = sampleSurface(p.solid, 1.0);
        benchmark::DoNotOptimize(samples.data());
    }
    state.counters["samples"] = double(p.samples.size());
}

void BM_Repulsion(benchmark::State &state)
{
    const Prepared &p = prepared();
    const auto raw = sampleSurface(p.solid, 1.0);
    for (auto _ : state) {
        state.PauseTiming();
        auto samples = raw;
        state.ResumeTiming();
        relaxSamples(p.solid, samples, kRepulsionRounds);
        benchmark::DoNotOptimize(samples.data());
    }
}

void BM_Pivoting(benchmark::State &state)
{
    const Prepared &p = prepared();
    for (auto _ : state) { // with the neighbour lists, as the pipeline builds them for pivoting
        auto faces = pivotBall(
            p.samples, p.points, pivotNeighbours(p.samples, p.points, 1.3), p.solid, 1.3);
        benchmark::DoNotOptimize(faces.data());
    }
    state.counters["faces"] = double(p.faces.size());
}

void BM_HoleClosing(benchmark::State &state)
{
    const Prepared &p = prepared();
    for (auto _ : state) {
        state.PauseTiming();
        auto faces = p.faces;
        auto points = p.points;
        state.ResumeTiming();
        closeHoles(points, faces);
        benchmark::DoNotOptimize(faces.data());
    }
}

void BM_Refinement(benchmark::State &state)
{
    const Prepared &p = prepared();
    for (auto _ : state) {
        state.PauseTiming();
        auto samples = p.samples;
        auto points = p.closedPoints;
        auto faces = p.closed;
        state.ResumeTiming();
        refineMesh(p.solid, samples, points, faces, 1.0);
        benchmark::DoNotOptimize(faces.data());
    }
}

void BM_VolumeSearch(benchmark::State &state)
{
    const Prepared &p = prepared();
    SkinSolid solid(p.input, 0.9);
    for (auto _ : state) {
        state.PauseTiming();
        auto samples = p.samples;
        solid.setAlpha(kOctopusAlpha * 1.01);
        std::vector<Eigen::Vector3d> points;
        state.ResumeTiming();
        auto r = searchAlpha(solid, samples, p.closed, solid.targetVolume(), points);
        benchmark::DoNotOptimize(&r);
    }
}

// The first guess of alpha a build without a hint makes: the solid's volume by rays, and the
// secant steps on it.
void BM_AlphaEstimate(benchmark::State &state)
{
    const Prepared &p = prepared();
    const SkinSolid solid(p.input, 1.0);
    double alpha = 0;
    for (auto _ : state) {
        alpha = guessAlpha(solid, solid.targetVolume());
        benchmark::DoNotOptimize(alpha);
    }
    state.counters["alpha"] = alpha;
}

void BM_Checks(benchmark::State &state)
{
    const Prepared &p = prepared();
    for (auto _ : state)
        benchmark::DoNotOptimize(verifyWatertight(p.finalPoints, p.finalFaces, true));
    state.counters["faces"] = double(p.finalFaces.size());
}

// The measures of how far a pass's mesh misses the distance bound (on the pivoted octopus): its
// vertices' and faces' distances from the solid, and the solid's beside its creases.
void BM_StandOff(benchmark::State &state)
{
    const Prepared &p = prepared();
    for (auto _ : state)
        benchmark::DoNotOptimize(worstStandOff(p.solid, p.points, p.faces));
}

void BM_CreaseGap(benchmark::State &state)
{
    const Prepared &p = prepared();
    for (auto _ : state)
        benchmark::DoNotOptimize(worstCreaseGap(p.solid, p.samples, p.points, p.faces));
}

// The reference checks of meshchecks.h (the tests' oracle), for comparison.
void BM_ChecksReference(benchmark::State &state)
{
    const Prepared &p = prepared();
    for (auto _ : state)
        benchmark::DoNotOptimize(isWatertight(p.finalPoints, p.finalFaces, true));
}

// The scan for crossing faces alone (hole closing's repair runs it on the pivoted mesh).
void BM_SelfIntersections(benchmark::State &state)
{
    const Prepared &p = prepared();
    for (auto _ : state)
        benchmark::DoNotOptimize(findSelfIntersections(p.finalPoints, p.finalFaces, 100000));
}

// End to end, as the editor's worker runs it: with the previous frame's alpha as a hint.
void BM_BuildSkinOctopus(benchmark::State &state)
{
    const SkinInput in = testing::octopus();
    SkinOptions options;
    options.alphaHint = kOctopusAlpha;
    options.checkSelfIntersections = state.range(0) != 0;
    SkinMesh last;
    for (auto _ : state) {
        last = buildSkin(in, options);
        benchmark::DoNotOptimize(&last);
    }
    buildCounters(state, last);
    state.counters["alpha"] = last.alpha;
}

// A built-in creature at frame 0 (loaded once per name).
const SkinInput &creaturePose(const std::string &name)
{
    static std::map<std::string, SkinInput> poses;
    auto it = poses.find(name);
    if (it == poses.end()) {
        const LoadResult loaded = loadDocument(
            QStringLiteral(":/creatures/%1.nereid").arg(QString::fromStdString(name)));
        SkinInput in;
        if (loaded.document) {
            const BallGraph &graph = loaded.document->graph;
            in = skinInputFromPose(graph, evaluatePose(graph, 0));
        }
        it = poses.emplace(name, std::move(in)).first;
    }
    return it->second;
}

// A built-in creature end to end, hinted with the alpha its first build (from scratch) finds,
// as the editor rebuilds it while a ball is dragged: in full, or as the editor's preview
// (LiveSkin: a coarser sampling, and the first verified mesh without passes for the distance
// bound).
void buildCreature(benchmark::State &state, const std::string &name, bool preview)
{
    const SkinInput &in = creaturePose(name);
    if (in.balls.empty()) {
        state.SkipWithError("creature not found among the built-in resources");
        return;
    }
    SkinOptions options;
    options.alphaHint = buildSkin(in, {}).alpha;
    if (preview) {
        options.resolution = LiveSkin::kPreviewResolution;
        options.retryForBounds = false;
    }
    SkinMesh last;
    for (auto _ : state) {
        last = buildSkin(in, options);
        benchmark::DoNotOptimize(&last);
    }
    buildCounters(state, last);
    state.counters["stand_off_pct"] = 100 * last.standOff;
}

void BM_BuildSkinCreature(benchmark::State &state, const std::string &name)
{
    buildCreature(state, name, false);
}

void BM_BuildSkinPreview(benchmark::State &state, const std::string &name)
{
    buildCreature(state, name, true);
}

// End to end from scratch (no hint: alpha is first guessed from the solid's volume).
void BM_BuildSkinOctopusCold(benchmark::State &state)
{
    const SkinInput in = testing::octopus();
    SkinMesh last;
    for (auto _ : state) {
        last = buildSkin(in, {});
        benchmark::DoNotOptimize(&last);
    }
    state.counters["faces"] = double(last.mesh.n_faces());
    state.counters["watertight"] = last.watertight ? 1 : 0;
    state.counters["peak_MB"] = peakMegabytes();
}

} // namespace

BENCHMARK(BM_Sampling)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Repulsion)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Pivoting)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HoleClosing)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Refinement)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VolumeSearch)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AlphaEstimate)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Checks)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ChecksReference)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StandOff)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CreaseGap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SelfIntersections)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildSkinOctopus)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildSkinOctopusCold)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildSkinCreature, octopus, std::string("octopus"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildSkinCreature, fish, std::string("fish"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildSkinCreature, eel, std::string("eel"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildSkinCreature, jellyfish, std::string("jellyfish"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildSkinCreature, manta, std::string("manta"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildSkinPreview, octopus, std::string("octopus"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildSkinPreview, fish, std::string("fish"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildSkinPreview, eel, std::string("eel"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildSkinPreview, jellyfish, std::string("jellyfish"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildSkinPreview, manta, std::string("manta"))->Unit(benchmark::kMillisecond);
int main(int argc, char **argv)
{
    benchmark::Initialize(&argc, argv);
    // As the command line does; NEREID_BENCH_DEFAULT_HEAP=1 measures with glibc's
    // default heap trimming.
    if (qEnvironmentVariableIntValue("NEREID_BENCH_DEFAULT_HEAP") != 1) {
        nereid::keepFreedHeapForReuse();
        nereid::shareHeapAcrossThreads();
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
