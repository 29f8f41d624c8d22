#include "views/viewport.h"

#include "model/document.h"
#include "model/edits.h"
#include "views/offscreengl.h"

#include <QMouseEvent>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>

namespace nereid {

namespace {

// 4× multisampling on a GPU. On a software rasteriser (Mesa's llvmpipe, softpipe) it doubles the
// cost of a moving view — 10 000 balls orbit at ~42 instead of ~80 frames/s — so there the view
// stays smooth instead. NEREID_VIEWPORT_SAMPLES=N overrides either choice.
int antialiasingSamples()
{
    static const int samples = [] {
        bool given = false;
        const int forced = qEnvironmentVariableIntValue("NEREID_VIEWPORT_SAMPLES", &given);
        if (given)
            return std::clamp(forced, 0, 16);
        OffscreenGL gl;
        if (!gl.create())
            return 4;
        const QByteArray renderer
            = reinterpret_cast<const char *>(gl.context().functions()->glGetString(GL_RENDERER));
        gl.doneCurrent();
        const bool software = renderer.contains("llvmpipe") || renderer.contains("softpipe")
                              || renderer.contains("swrast");
        return software ? 0 : 4;
    }();
    return samples;
}

} // namespace

Viewport::Viewport(QWidget *parent)
    : QOpenGLWidget(parent)
{
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(antialiasingSamples());
    setFormat(format);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(200, 150);
}

Viewport::~Viewport()
{
    // The base class destroys the context after this object is gone: release now, and stop
    // listening for that.
    if (context())
        disconnect(context(), nullptr, this, nullptr);
    releaseGl();
}

bool Viewport::isOpenGLAvailable()
{
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    QOpenGLContext context;
    context.setFormat(format);
    if (!context.create())
        return false;
    const auto version = context.format().version();
    return version >= qMakePair(3, 3);
}

void Viewport::setDocument(Document *document)
{
    if (m_document == document)
        return;
    if (m_document)
        m_document->disconnect(this);
    m_document = document;
    if (m_document) {
        connect(m_document, &Document::poseChanged, this, &Viewport::markBallsDirty);
        connect(m_document, &Document::selectionChanged, this, &Viewport::markBallsDirty);
        connect(m_document, &Document::documentReset, this, [this] {
            updateGround();
            frameAll();
        });
        updateGround();
        frameAll();
    }
    markBallsDirty();
}

void Viewport::setDisplayMode(DisplayMode mode)
{
    if (mode == m_displayMode)
        return;
    m_displayMode = mode;
    update();
    emit displayModeChanged(mode);
}

void Viewport::setSkin(std::shared_ptr<const SkinGeometry> skin)
{
    m_skin = std::move(skin);
    m_skinDirty = true;
    if (m_displayMode != DisplayMode::Balls)
        update();
}

void Viewport::markBallsDirty()
{
    m_ballsDirty = true;
    update();
}

void Viewport::syncCameraSize() const
{
    m_camera.size = size();
}

void Viewport::updateGround()
{
    double lowest = std::numeric_limits<double>::infinity();
    if (m_document) {
        const Pose &pose = m_document->pose();
        for (int slot : m_document->graph().order())
            lowest = std::min(lowest, pose.centers[slot].z() - pose.radii[slot]);
    }
    m_renderer.setGroundZ(std::isfinite(lowest) ? lowest : 0);
}

QPointF Viewport::project(const Eigen::Vector3d &p) const
{
    syncCameraSize();
    return m_camera.project(p);
}

Ray Viewport::rayAt(const QPointF &pos) const
{
    syncCameraSize();
    return m_camera.rayAt(pos);
}

void Viewport::frameSelection()
{
    if (!m_document)
        return;
    if (m_document->selection().empty())
        frameAll();
    else
        frameBalls(m_document->selection());
}

void Viewport::frameAll()
{
    if (!m_document)
        return;
    std::vector<int> ids;
    for (int slot : m_document->graph().order())
        ids.push_back(m_document->graph().atSlot(slot).id);
    frameBalls(ids);
}

void Viewport::frameBalls(const std::vector<int> &ids)
{
    const BallGraph &graph = m_document->graph();
    const Pose &pose = m_document->pose();
    Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d high = -low;
    for (int id : ids) {
        const int slot = graph.slotOf(id);
        if (slot < 0)
            continue;
        low = low.cwiseMin(pose.centers[slot] - Eigen::Vector3d::Constant(pose.radii[slot]));
        high = high.cwiseMax(pose.centers[slot] + Eigen::Vector3d::Constant(pose.radii[slot]));
    }
    if (m_camera.frameBox(low, high))
        update();
}

void Viewport::initializeGL()
{
    connect(context(),
            &QOpenGLContext::aboutToBeDestroyed,
            this,
            &Viewport::releaseGl,
            Qt::UniqueConnection);
    if (!context() || !context()->isValid()) {
        m_error = tr("No OpenGL context could be created: the 3D view is not available.");
        return;
    }
    const auto version = context()->format().version();
    if (version < qMakePair(3, 3) || context()->isOpenGLES()) {
        m_error = tr("The 3D view needs OpenGL 3.3; this system offers %1.%2.")
                      .arg(version.first)
                      .arg(version.second);
        return;
    }
    QString log;
    if (!m_renderer.initialize(&log)) {
        m_error = tr("The 3D view's shaders did not compile:\n%1").arg(log);
        return;
    }
    m_error.clear();
    // A new context (docking re-creates it) starts with empty buffers.
    m_ballsDirty = true;
    m_skinDirty = true;
}

void Viewport::releaseGl()
{
    if (!m_renderer.isReady())
        return;
    makeCurrent();
    m_renderer.release();
    doneCurrent();
}

void Viewport::resizeGL(int, int) {}

void Viewport::paintMessage(const QString &text)
{
    QPainter painter(this);
    painter.fillRect(rect(), QColor(60, 60, 66));
    painter.setPen(Qt::white);
    painter.drawText(rect().adjusted(20, 20, -20, -20), Qt::AlignCenter | Qt::TextWordWrap, text);
}

void Viewport::paintGL()
{
    if (!m_renderer.isReady()) {
        paintMessage(m_error.isEmpty() ? tr("The 3D view is not available.") : m_error);
        return;
    }
    ++m_paintCount;
    if (m_ballsDirty && m_document) {
        m_renderer.setBalls(m_document->graph(), m_document->pose(), m_document->selection());
        m_ballsDirty = false;
    }
    if (m_skinDirty) {
        m_renderer.setSkin(m_skin);
        m_skinDirty = false;
    }
    m_renderer.setDisplayMode(m_displayMode);
    syncCameraSize();
    m_renderer.render(m_camera);
}

void Viewport::mousePressEvent(QMouseEvent *event)
{
    m_pressPos = m_lastPos = event->position();
    m_dragMoved = false;
    const bool alt = event->modifiers() & Qt::AltModifier;
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    if (event->button() == Qt::MiddleButton || event->button() == Qt::RightButton
        || (event->button() == Qt::LeftButton && alt && shift)) {
        m_gesture = Gesture::Pan;
        return;
    }
    if (event->button() != Qt::LeftButton)
        return;
    if (alt || !m_document) {
        m_gesture = Gesture::Orbit;
        return;
    }
    const int id = pickBall(m_document->graph(), m_document->pose(), rayAt(event->position()));
    if (id < 0) {
        if (!(event->modifiers() & Qt::ControlModifier))
            m_document->setSelection({});
        m_gesture = Gesture::Orbit;
        return;
    }
    std::vector<int> selection = m_document->selection();
    if (event->modifiers() & Qt::ControlModifier) {
        const auto it = std::find(selection.begin(), selection.end(), id);
        if (it != selection.end())
            selection.erase(it);
        else
            selection.insert(selection.begin(), id);
        m_document->setSelection(selection);
        m_gesture = Gesture::None;
        return;
    }
    m_document->setSelection({id});
    const int slot = m_document->graph().slotOf(id);
    m_dragBall = id;
    m_dragPlanePoint = m_document->pose().centers[slot];
    m_dragStartRadius = m_document->pose().radii[slot];
    ++m_dragKey; // a new drag: its first step must not merge into the previous drag
    m_gesture = shift ? Gesture::ResizeBall : Gesture::PoseBall;
}

void Viewport::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF pos = event->position();
    const QPointF delta = pos - m_lastPos;
    m_lastPos = pos;
    syncCameraSize();
    switch (m_gesture) {
    case Gesture::None:
        return;
    case Gesture::Orbit:
        m_camera.orbit(delta);
        update();
        return;
    case Gesture::Pan:
        m_camera.pan(delta);
        update();
        return;
    case Gesture::PoseBall:
    case Gesture::ResizeBall:
        break;
    }
    if (!m_document || (!m_dragMoved && (pos - m_pressPos).manhattanLength() < 3))
        return;
    m_dragMoved = true;
    const Scene &scene = m_document->scene();
    if (m_gesture == Gesture::ResizeBall) {
        const double radius = m_dragStartRadius * std::exp(-(pos.y() - m_pressPos.y()) * 0.01);
        m_document->perform(setDof(scene, m_dragBall, Dof::Radius, radius, m_document->isAutoKey()),
                            tr("Resize Ball"),
                            m_dragKey);
        return;
    }
    const std::optional<Eigen::Vector3d> target = intersectPlane(
        rayAt(pos), m_dragPlanePoint, (m_camera.target - m_camera.eye()).normalized());
    if (!target)
        return;
    // A refused step is skipped; the next move tries again from the last valid pose.
    m_document->perform(moveTowardPoint(scene, m_dragBall, *target, m_document->isAutoKey()),
                        tr("Drag Ball"),
                        m_dragKey);
}

void Viewport::mouseReleaseEvent(QMouseEvent *)
{
    m_gesture = Gesture::None;
    m_dragBall = -1;
}

void Viewport::wheelEvent(QWheelEvent *event)
{
    m_camera.zoom(event->angleDelta().y());
    update();
}

void Viewport::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_F && event->modifiers() == Qt::NoModifier)
        frameSelection();
    else if (event->key() == Qt::Key_Home)
        frameAll();
    else
        QOpenGLWidget::keyPressEvent(event);
}

} // namespace nereid
