// Model benchmarks: posing, loading and saving 100 000 balls; an edit with its collision check.
#include "model/documentio.h"
#include "model/edits.h"
#include "model/kinematics.h"
#include "tests/support/randomcreature.h"

#include <benchmark/benchmark.h>

using namespace nereid;

namespace {

/// Ten-ball chains on a grid of roots, gently bent: one edit moves part of one chain.
BallGraph forest(int roots, int length)
{
    return test::forest(roots, length, {4.0, 2.0, false});
}

void evaluatePoseAnimated(benchmark::State &state)
{
    const BallGraph graph = test::chain(static_cast<int>(state.range(0)), true);
    double frame = 0;
    Pose pose; // reused frame to frame, as playback does
    for (auto _ : state) {
        evaluatePoseInto(pose, graph, frame);
        benchmark::DoNotOptimize(pose.centers.back());
        frame += 0.7;
    }
    state.SetItemsProcessed(state.iterations() * graph.size());
    state.counters["ns_per_ball"]
        = benchmark::Counter(static_cast<double>(state.iterations() * graph.size()),
                             benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(evaluatePoseAnimated)->Arg(100000)->Unit(benchmark::kMillisecond);

void saveDocumentBench(benchmark::State &state)
{
    DocumentData document;
    document.graph = test::randomGraph(1, {static_cast<int>(state.range(0)), true, 0.1, 2.0});
    std::size_t bytes = 0;
    for (auto _ : state) {
        const QByteArray json = serializeDocument(document);
        bytes = static_cast<std::size_t>(json.size());
        benchmark::DoNotOptimize(json.data());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
}
BENCHMARK(saveDocumentBench)->Arg(100000)->Unit(benchmark::kMillisecond);

void loadDocumentBench(benchmark::State &state)
{
    DocumentData document;
    document.graph = test::randomGraph(1, {static_cast<int>(state.range(0)), true, 0.1, 2.0});
    const QByteArray json = serializeDocument(document);
    for (auto _ : state) {
        LoadResult loaded = parseDocument(json);
        if (!loaded.document)
            state.SkipWithError("load failed");
        benchmark::DoNotOptimize(loaded.document->graph.size());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * json.size()));
}
BENCHMARK(loadDocumentBench)->Arg(100000)->Unit(benchmark::kMillisecond);

void editWithCollisionCheck(benchmark::State &state)
{
    const int balls = static_cast<int>(state.range(0));
    Scene scene(forest(balls / 10, 9), 0);
    // The tip of the middle chain swings back and forth: each edit moves one ball (and each is
    // a real collision check against the index of every other ball).
    const int tip = (balls / 20) * 10 + 9;
    double angle = 10;
    for (auto _ : state) {
        angle = -angle;
        const EditResult edit = setDof(scene, tip, Dof::Theta2, angle, false);
        if (applyEdit(scene, edit))
            state.SkipWithError("edit refused");
    }
}
BENCHMARK(editWithCollisionCheck)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

void editMovingSubtree(benchmark::State &state)
{
    // The same, but turning the base of a chain: ten balls move.
    const int balls = static_cast<int>(state.range(0));
    Scene scene(forest(balls / 10, 9), 0);
    const int base = (balls / 20) * 10 + 1;
    double angle = -80;
    for (auto _ : state) {
        angle = angle == -80 ? -100 : -80;
        if (applyEdit(scene, setDof(scene, base, Dof::Theta1, angle, false)))
            state.SkipWithError("edit refused");
    }
}
BENCHMARK(editMovingSubtree)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
