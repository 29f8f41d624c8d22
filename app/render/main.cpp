// nereid-render FILE --frames A:B -o OUT [--size WxH]: renders each whole frame of A..B the way
// the editor's viewport shows the balls, to OUT (a printf pattern such as frame_%04d.png).
// Needs a display with OpenGL 3.3 (e.g. run under `xvfb-run -a`); exit codes as nereid-cli.
#include "app/cli/framerange.h"
#include "model/documentio.h"
#include "model/kinematics.h"
#include "views/viewcamera.h"
#include "views/viewportrenderer.h"

#include <QGuiApplication>
#include <QImage>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QRegularExpression>
#include <QSurfaceFormat>

#include <cmath>
#include <cstdio>
#include <limits>

using namespace nereid;

namespace {

constexpr int kUsage = 1;
constexpr int kInvalidFile = 2;

int fail(int code, const QString &message)
{
    std::fprintf(stderr, "nereid-render: %s\n", qPrintable(message));
    return code;
}

bool hasDisplay()
{
    return qEnvironmentVariableIsSet("DISPLAY") || qEnvironmentVariableIsSet("WAYLAND_DISPLAY")
           || qEnvironmentVariableIsSet("QT_QPA_PLATFORM");
}

// OUT with its one %d / %0Nd replaced by the frame number (no printf on the user's text).
QString framePath(const QString &pattern, int frame)
{
    static const QRegularExpression conversion(QStringLiteral("%(0?)(\\d*)d"));
    const QRegularExpressionMatch m = conversion.match(pattern);
    if (!m.hasMatch())
        return pattern;
    const int width = m.captured(2).toInt();
    const QString number
        = QStringLiteral("%1").arg(frame, width, 10, QChar(m.captured(1).isEmpty() ? u' ' : u'0'));
    return QString(pattern).replace(m.capturedStart(), m.capturedLength(), number);
}

} // namespace

int main(int argc, char **argv)
{
    QStringList words;
    for (int i = 1; i < argc; ++i)
        words << QString::fromLocal8Bit(argv[i]);
    QString file, frames, out, size = QStringLiteral("960x720");
    for (qsizetype i = 0; i < words.size(); ++i) {
        const QString &w = words[i];
        if (w == QLatin1String("--frames") || w == QLatin1String("-o")
            || w == QLatin1String("--size")) {
            if (i + 1 >= words.size())
                return fail(kUsage, QStringLiteral("%1 needs a value").arg(w));
            (w == QLatin1String("--frames") ? frames
             : w == QLatin1String("-o")     ? out
                                            : size)
                = words[++i];
        } else if (w.startsWith(u'-')) {
            return fail(kUsage, QStringLiteral("unknown option %1").arg(w));
        } else if (file.isEmpty()) {
            file = w;
        } else {
            return fail(kUsage, QStringLiteral("needs exactly one FILE"));
        }
    }
    if (file.isEmpty() || out.isEmpty())
        return fail(kUsage,
                    QStringLiteral("usage: nereid-render FILE [--frames A:B] -o OUT%04d.png "
                                   "[--size WxH]"));
    const auto range = parseFrameRange(frames.isEmpty() ? QStringLiteral("0:0") : frames);
    if (!range)
        return fail(kUsage, QStringLiteral("--frames needs A:B with whole frames A ≤ B"));
    const QRegularExpressionMatch sizeMatch
        = QRegularExpression(QStringLiteral("^(\\d+)x(\\d+)$")).match(size);
    if (!sizeMatch.hasMatch() || sizeMatch.captured(1).toInt() < 16
        || sizeMatch.captured(2).toInt() < 16 || sizeMatch.captured(1).toInt() > 8192
        || sizeMatch.captured(2).toInt() > 8192)
        return fail(kUsage, QStringLiteral("--size needs WxH, 16 to 8192 pixels each"));
    const QSize pixels(sizeMatch.captured(1).toInt(), sizeMatch.captured(2).toInt());
    if (range->size() > 1 && framePath(out, 0) == framePath(out, 1))
        return fail(kUsage,
                    QStringLiteral("-o needs a pattern such as frame_%04d.png for "
                                   "several frames"));

    const LoadResult loaded = loadDocument(file);
    if (!loaded.document)
        return fail(kInvalidFile, file + QStringLiteral(": ") + loaded.error);
    const BallGraph &graph = loaded.document->graph;

    if (!hasDisplay())
        return fail(kUsage,
                    QStringLiteral("needs a display with OpenGL 3.3; run it under "
                                   "xvfb-run -a, for example"));
    QGuiApplication app(argc, argv);
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    QOffscreenSurface surface;
    surface.setFormat(format);
    surface.create();
    QOpenGLContext context;
    context.setFormat(format);
    if (!surface.isValid() || !context.create() || !context.makeCurrent(&surface))
        return fail(kUsage,
                    QStringLiteral("no OpenGL 3.3 context: needs a display with OpenGL "
                                   "(run it under xvfb-run -a, for example)"));
    ViewportRenderer renderer;
    QString error;
    if (!renderer.initialize(&error))
        return fail(kUsage, QStringLiteral("OpenGL: %1").arg(error));

    // One camera for every frame: it frames the creature's whole motion over the range.
    const double inf = std::numeric_limits<double>::infinity();
    Eigen::Vector3d low(inf, inf, inf), high(-inf, -inf, -inf);
    std::vector<Pose> poses;
    for (double frame : *range) {
        poses.push_back(evaluatePose(graph, frame));
        for (int slot : graph.order()) {
            const Pose &pose = poses.back();
            const Eigen::Vector3d r = Eigen::Vector3d::Constant(pose.radii[slot]);
            low = low.cwiseMin(pose.centers[slot] - r);
            high = high.cwiseMax(pose.centers[slot] + r);
        }
    }
    ViewCamera camera;
    camera.size = pixels;
    camera.frameBox(low, high);
    renderer.setGroundZ(std::isfinite(low.z()) ? low.z() : 0);

    QOpenGLFramebufferObjectFormat fboFormat;
    fboFormat.setAttachment(QOpenGLFramebufferObject::Depth);
    fboFormat.setSamples(4);
    QOpenGLFramebufferObject fbo(pixels, fboFormat);
    if (!fbo.isValid())
        return fail(kUsage, QStringLiteral("could not make an OpenGL framebuffer"));
    auto *gl = context.functions();
    for (std::size_t i = 0; i < poses.size(); ++i) {
        fbo.bind();
        gl->glViewport(0, 0, pixels.width(), pixels.height());
        renderer.setBalls(graph, poses[i], {});
        renderer.render(camera);
        const QImage image = fbo.toImage();
        const QString path = framePath(out, int((*range)[i]));
        if (!image.save(path))
            return fail(kInvalidFile, QStringLiteral("could not write %1").arg(path));
        std::printf("%s\n", qPrintable(path));
    }
    renderer.release();
    context.doneCurrent();
    return 0;
}
