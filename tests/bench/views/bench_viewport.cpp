// Viewport benchmarks: one frame of the ViewportRenderer with 10 000 balls drawn into a
// 1280 × 800 framebuffer object (argument: MSAA samples, 4 as the Viewport uses on a GPU, or 0
// as on a software rasteriser), waited
// for with glFinish: the same frame again, a redraw with the camera moved, a redraw after the
// pose changed (playback: evaluate + upload + draw) and after the selection changed (one ball's
// colour uploaded). CPU time is the whole process's (Mesa's rasteriser threads included), so on
// a loaded machine CPU / cores bounds what the frame costs. frameView sweeps fixed poses and
// camera angles, frameCloseUp zooms in until the balls fill the view. Run under `xvfb-run -a`.
#include "model/scene.h"
#include "tests/support/randomcreature.h"
#include "views/heapreuse.h"
#include "views/offscreengl.h"
#include "views/viewportrenderer.h"

#include <QGuiApplication>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>

#include <benchmark/benchmark.h>

#include <memory>

using namespace nereid;

namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 800;

/// 100 roots on a grid, each carrying an animated chain of 99 balls: 10 000 balls.
BallGraph forest(int roots, int length)
{
    return test::forest(roots, length, {8.0, 0.0, true});
}

/// An offscreen GL 3.3 core context with a framebuffer object bound, and a renderer in it
/// showing the forest framed whole.
struct Fixture
{
    OffscreenGL gl;
    std::unique_ptr<QOpenGLFramebufferObject> fbo;
    ViewportRenderer renderer;
    Scene scene{forest(100, 99)};
    ViewCamera camera;
    bool ok = false;

    explicit Fixture(int samples)
    {
        if (!gl.create(24))
            return;
        QOpenGLFramebufferObjectFormat fboFormat;
        fboFormat.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
        fboFormat.setSamples(samples);
        fbo = std::make_unique<QOpenGLFramebufferObject>(kWidth, kHeight, fboFormat);
        fbo->bind();
        gl.context().functions()->glViewport(0, 0, kWidth, kHeight);
        QString error;
        if (!renderer.initialize(&error))
            return;
        reset(0);
        // Mesa compiles shader variants at their first draw: keep that out of the timings.
        for (int i = 0; i < 3; ++i)
            renderer.render(camera);
        finish();
        ok = true;
    }
    ~Fixture()
    {
        if (gl.makeCurrent()) {
            renderer.release();
            fbo.reset();
            gl.doneCurrent();
        }
    }
    void finish() { gl.context().functions()->glFinish(); }
    /// Puts the forest at animation frame \a frame with nothing selected, seen framed whole
    /// from \a yaw degrees, so every case starts from a known view.
    void reset(double frame, double yaw = -60)
    {
        scene.setFrame(frame);
        renderer.setBalls(scene.graph(), scene.pose(), {});
        Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
        for (int slot : scene.graph().order()) {
            low = low.cwiseMin(scene.pose().centers[slot]);
            high = high.cwiseMax(scene.pose().centers[slot]);
        }
        camera = ViewCamera{};
        camera.size = QSize(kWidth, kHeight);
        camera.yaw = yaw;
        camera.frameBox(low, high);
    }
};

/// The fixture of the running case's sample count (0: no multisampling; 4: what the Viewport
/// asks for on a GPU). Only one exists at a time, as in the editor: a second context and
/// framebuffer alive beside the first made Mesa's frames slower by up to half. Freed before the
/// application object goes.
std::unique_ptr<Fixture> g_fixture;
int g_fixtureSamples = -1;

Fixture &fixture(int samples = 4)
{
    if (!g_fixture || g_fixtureSamples != samples) {
        g_fixture.reset();
        g_fixture = std::make_unique<Fixture>(samples);
        g_fixtureSamples = samples;
    }
    return *g_fixture;
}

void reportFps(benchmark::State &state)
{
    state.counters["fps"]
        = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["balls"] = fixture(int(state.range(0))).renderer.instanceCount();
}

/// Draws the fixture's frame again and again, nothing changed.
void drawRepeatedly(benchmark::State &state, Fixture &f)
{
    for (auto _ : state) {
        f.renderer.render(f.camera);
        f.finish();
    }
    reportFps(state);
}

bool ready(benchmark::State &state)
{
    if (!fixture(int(state.range(0))).ok) {
        state.SkipWithError("no OpenGL 3.3 core context (run under xvfb-run -a)");
        return false;
    }
    return true;
}

/// A redraw with nothing changed but the camera: no upload at all.
void frameStatic(benchmark::State &state)
{
    if (!ready(state))
        return;
    Fixture &f = fixture(int(state.range(0)));
    for (auto _ : state) {
        f.camera.yaw += 0.5;
        f.renderer.render(f.camera);
        f.finish();
    }
    reportFps(state);
}
BENCHMARK(frameStatic)
    ->Arg(4)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// The same frame drawn again: the renderer's and the rasteriser's cost with nothing to update.
void frameRepeat(benchmark::State &state)
{
    if (!ready(state))
        return;
    drawRepeatedly(state, fixture(int(state.range(0))));
}
BENCHMARK(frameRepeat)
    ->Arg(4)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// Playback: every frame re-poses all 10 000 balls, uploads them and draws.
void framePoseChange(benchmark::State &state)
{
    if (!ready(state))
        return;
    Fixture &f = fixture(int(state.range(0)));
    double frame = 0;
    qint64 bytes = 0;
    for (auto _ : state) {
        frame += 1;
        f.scene.setFrame(frame);
        f.renderer.setBalls(f.scene.graph(), f.scene.pose(), {});
        bytes += f.renderer.lastUploadBytes();
        f.renderer.render(f.camera);
        f.finish();
    }
    reportFps(state);
    state.counters["upload_kB"] = double(bytes) / 1024.0 / double(state.iterations());
}
BENCHMARK(framePoseChange)
    ->Arg(4)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// A click: the selection moves to another ball; only two balls' colours go to the GPU.
void frameSelectionChange(benchmark::State &state)
{
    if (!ready(state))
        return;
    Fixture &f = fixture(int(state.range(0)));
    int id = 0;
    qint64 bytes = 0;
    for (auto _ : state) {
        id = (id + 37) % f.scene.graph().size();
        f.renderer.setBalls(f.scene.graph(), f.scene.pose(), {id});
        bytes += f.renderer.lastUploadBytes();
        f.renderer.render(f.camera);
        f.finish();
    }
    reportFps(state);
    state.counters["upload_kB"] = double(bytes) / 1024.0 / double(state.iterations());
}
BENCHMARK(frameSelectionChange)
    ->Arg(4)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// One view of the forest: args samples, animation frame, camera yaw (degrees).
void frameView(benchmark::State &state)
{
    if (!ready(state))
        return;
    Fixture &f = fixture(int(state.range(0)));
    f.reset(double(state.range(1)), double(state.range(2)));
    drawRepeatedly(state, f);
}
BENCHMARK(frameView)
    ->ArgsProduct({{0}, {0, 12, 24, 36}, {-60, 0, 45, 90}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// Zoomed in until the balls fill the whole view (the rasteriser's worst case: every pixel
/// shaded, several layers deep). Args: samples, how far in as a percentage of the framed
/// distance.
void frameCloseUp(benchmark::State &state)
{
    if (!ready(state))
        return;
    Fixture &f = fixture(int(state.range(0)));
    f.reset(0);
    f.camera.distance *= double(state.range(1)) / 100.0;
    drawRepeatedly(state, f);
}
BENCHMARK(frameCloseUp)
    ->ArgsProduct({{0}, {50, 25, 10}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// The CPU side of a pose update alone: filling and diffing the instance arrays, uploading.
void updateBallsOnly(benchmark::State &state)
{
    if (!ready(state))
        return;
    Fixture &f = fixture(int(state.range(0)));
    double frame = 0.5;
    for (auto _ : state) {
        state.PauseTiming();
        frame += 1;
        f.scene.setFrame(frame);
        state.ResumeTiming();
        f.renderer.setBalls(f.scene.graph(), f.scene.pose(), {});
    }
}
BENCHMARK(updateBallsOnly)->Arg(4)->Unit(benchmark::kMicrosecond);

} // namespace

int main(int argc, char **argv)
{
    benchmark::Initialize(&argc, argv);
    // As the editor does; NEREID_BENCH_DEFAULT_HEAP=1 measures with glibc's default trimming.
    if (qEnvironmentVariableIntValue("NEREID_BENCH_DEFAULT_HEAP") != 1)
        keepFreedHeapForReuse();
    QGuiApplication app(argc, argv);
    if (fixture().ok)
        benchmark::AddCustomContext(
            "gl_renderer",
            reinterpret_cast<const char *>(
                fixture().gl.context().functions()->glGetString(GL_RENDERER)));
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    g_fixture.reset();
    return 0;
}
