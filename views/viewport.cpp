#include "views/viewport.h"

#include "model/document.h"
#include "model/edits.h"

#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QPainter>
#include <QWheelEvent>

#include <array>
#include <cmath>
#include <map>

namespace nereid {

namespace {

constexpr double kFieldOfView = 40; // degrees, vertical

const char *kSphereVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 sphere;   // center, radius
layout(location = 2) in vec4 color;
uniform mat4 viewProjection;
uniform mat4 view;
out vec3 viewNormal;
out vec4 fragColor;
void main() {
    vec3 world = sphere.xyz + sphere.w * position;
    viewNormal = mat3(view) * position;
    fragColor = color;
    gl_Position = viewProjection * vec4(world, 1.0);
})";

const char *kSphereFragmentShader = R"(#version 330 core
in vec3 viewNormal;
in vec4 fragColor;
out vec4 outColor;
void main() {
    vec3 n = normalize(viewNormal);
    vec3 light = normalize(vec3(0.3, 0.5, 1.0));
    float diffuse = max(dot(n, light), 0.0);
    float specular = pow(max(dot(reflect(-light, n), vec3(0, 0, 1)), 0.0), 32.0);
    vec3 rgb = fragColor.rgb * (0.25 + 0.75 * diffuse) + vec3(0.35 * specular);
    outColor = vec4(rgb, 1.0);
})";

const char *kLineVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 color;
uniform mat4 viewProjection;
out vec3 lineColor;
void main() {
    lineColor = color;
    gl_Position = viewProjection * vec4(position, 1.0);
})";

const char *kLineFragmentShader = R"(#version 330 core
in vec3 lineColor;
out vec4 outColor;
void main() { outColor = vec4(lineColor, 1.0); })";

/// A unit icosphere subdivided \a levels times: vertices (= normals) and triangle indices.
void makeIcosphere(int levels,
                   std::vector<Eigen::Vector3f> *vertices,
                   std::vector<quint32> *indices)
{
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
    *vertices = {{-1, t, 0},
                 {1, t, 0},
                 {-1, -t, 0},
                 {1, -t, 0},
                 {0, -1, t},
                 {0, 1, t},
                 {0, -1, -t},
                 {0, 1, -t},
                 {t, 0, -1},
                 {t, 0, 1},
                 {-t, 0, -1},
                 {-t, 0, 1}};
    for (auto &v : *vertices)
        v.normalize();
    *indices = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<quint32, quint32>, quint32> midpoints;
        const auto midpoint = [&](quint32 a, quint32 b) {
            const auto key = std::minmax(a, b);
            const auto it = midpoints.find(key);
            if (it != midpoints.end())
                return it->second;
            vertices->push_back(((*vertices)[a] + (*vertices)[b]).normalized());
            const auto index = static_cast<quint32>(vertices->size() - 1);
            midpoints.emplace(key, index);
            return index;
        };
        std::vector<quint32> next;
        for (std::size_t i = 0; i < indices->size(); i += 3) {
            const quint32 a = (*indices)[i], b = (*indices)[i + 1], c = (*indices)[i + 2];
            const quint32 ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        *indices = std::move(next);
    }
}

std::array<float, 4> kindColor(BallKind kind)
{
    switch (kind) {
    case BallKind::Ball0:
        return {0.30f, 0.55f, 0.95f, 1};
    case BallKind::Ball1:
        return {0.75f, 0.78f, 0.72f, 1};
    case BallKind::Ball2:
        return {0.95f, 0.62f, 0.25f, 1};
    case BallKind::Ball3:
        return {0.65f, 0.40f, 0.90f, 1};
    }
    return {1, 1, 1, 1};
}

QVector3D toQt(const Eigen::Vector3d &v)
{
    return QVector3D(float(v.x()), float(v.y()), float(v.z()));
}

} // namespace

Viewport::Viewport(QWidget *parent)
    : QOpenGLWidget(parent)
{
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(4);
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
        connect(m_document, &Document::poseChanged, this, &Viewport::markDirty);
        connect(m_document, &Document::selectionChanged, this, &Viewport::markDirty);
        connect(m_document, &Document::documentReset, this, [this] {
            updateGround();
            frameAll();
        });
        updateGround();
        frameAll();
    }
    markDirty();
}

void Viewport::markDirty()
{
    m_dirty = true;
    update();
}

void Viewport::updateGround()
{
    if (!m_document || m_document->graph().isEmpty()) {
        m_groundZ = 0;
        return;
    }
    const Pose &pose = m_document->pose();
    double lowest = std::numeric_limits<double>::infinity();
    for (int slot : m_document->graph().order())
        lowest = std::min(lowest, pose.centers[slot].z() - pose.radii[slot]);
    m_groundZ = lowest;
}

Eigen::Vector3d Viewport::eye() const
{
    const double yaw = qDegreesToRadians(m_yaw), pitch = qDegreesToRadians(m_pitch);
    return m_target
           + m_distance
                 * Eigen::Vector3d(std::cos(pitch) * std::cos(yaw),
                                   std::cos(pitch) * std::sin(yaw),
                                   std::sin(pitch));
}

QMatrix4x4 Viewport::viewMatrix() const
{
    QMatrix4x4 view;
    view.lookAt(toQt(eye()), toQt(m_target), QVector3D(0, 0, 1));
    return view;
}

QMatrix4x4 Viewport::projectionMatrix() const
{
    QMatrix4x4 projection;
    const float aspect = height() > 0 ? float(width()) / float(height()) : 1.0f;
    projection.perspective(
        float(kFieldOfView), aspect, float(m_distance * 0.01), float(m_distance * 100));
    return projection;
}

QPointF Viewport::project(const Eigen::Vector3d &p) const
{
    const QVector3D ndc = (projectionMatrix() * viewMatrix()).map(toQt(p));
    return QPointF((ndc.x() + 1) / 2 * width(), (1 - ndc.y()) / 2 * height());
}

Ray Viewport::rayAt(const QPointF &pos) const
{
    const QMatrix4x4 inverse = (projectionMatrix() * viewMatrix()).inverted();
    const float x = float(2 * pos.x() / std::max(1, width()) - 1);
    const float y = float(1 - 2 * pos.y() / std::max(1, height()));
    const QVector3D nearPoint = inverse.map(QVector3D(x, y, -1));
    const QVector3D farPoint = inverse.map(QVector3D(x, y, 1));
    Ray ray;
    ray.origin = Eigen::Vector3d(nearPoint.x(), nearPoint.y(), nearPoint.z());
    ray.direction = Eigen::Vector3d(farPoint.x(), farPoint.y(), farPoint.z()) - ray.origin;
    ray.direction.normalize();
    return ray;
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
    if (!low.allFinite() || !high.allFinite())
        return;
    m_target = (low + high) / 2;
    const double radius = std::max(0.5 * (high - low).norm(), 1e-3);
    m_distance = 1.1 * radius / std::sin(qDegreesToRadians(kFieldOfView / 2));
    markDirty();
}

void Viewport::initializeGL()
{
    m_glReady = false;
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
    initializeOpenGLFunctions();

    m_sphereProgram = std::make_unique<QOpenGLShaderProgram>();
    m_lineProgram = std::make_unique<QOpenGLShaderProgram>();
    const bool ok
        = m_sphereProgram->addShaderFromSourceCode(QOpenGLShader::Vertex, kSphereVertexShader)
          && m_sphereProgram->addShaderFromSourceCode(QOpenGLShader::Fragment,
                                                      kSphereFragmentShader)
          && m_sphereProgram->link()
          && m_lineProgram->addShaderFromSourceCode(QOpenGLShader::Vertex, kLineVertexShader)
          && m_lineProgram->addShaderFromSourceCode(QOpenGLShader::Fragment, kLineFragmentShader)
          && m_lineProgram->link();
    if (!ok) {
        m_error = tr("The 3D view's shaders did not compile:\n%1%2")
                      .arg(m_sphereProgram->log(), m_lineProgram->log());
        return;
    }

    std::vector<Eigen::Vector3f> vertices;
    std::vector<quint32> indices;
    makeIcosphere(2, &vertices, &indices);
    m_sphereIndexCount = static_cast<int>(indices.size());

    m_sphereVao.create();
    m_sphereVao.bind();
    m_sphereVertices.create();
    m_sphereVertices.bind();
    m_sphereVertices.allocate(vertices.data(), int(vertices.size() * sizeof(Eigen::Vector3f)));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
    m_sphereIndices.create();
    m_sphereIndices.bind();
    m_sphereIndices.allocate(indices.data(), int(indices.size() * sizeof(quint32)));
    m_instances.create();
    m_instances.setUsagePattern(QOpenGLBuffer::DynamicDraw);
    m_instances.bind();
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 8 * sizeof(float), nullptr);
    glVertexAttribDivisor(1, 1);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(
        2, 4, GL_FLOAT, GL_FALSE, 8 * sizeof(float), reinterpret_cast<void *>(4 * sizeof(float)));
    glVertexAttribDivisor(2, 1);
    m_sphereVao.release();

    m_lineVao.create();
    m_lineVao.bind();
    m_lines.create();
    m_lines.setUsagePattern(QOpenGLBuffer::DynamicDraw);
    m_lines.bind();
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(
        1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void *>(3 * sizeof(float)));
    m_lineVao.release();

    m_error.clear();
    m_glReady = true;
    m_dirty = true;
}

void Viewport::releaseGl()
{
    if (!m_sphereProgram && !m_lineProgram)
        return;
    makeCurrent();
    m_sphereVao.destroy();
    m_lineVao.destroy();
    m_sphereVertices.destroy();
    m_sphereIndices.destroy();
    m_instances.destroy();
    m_lines.destroy();
    m_sphereProgram.reset();
    m_lineProgram.reset();
    m_glReady = false;
    doneCurrent();
}

void Viewport::resizeGL(int, int) {}

void Viewport::rebuildBuffers()
{
    std::vector<float> instances;
    std::vector<float> lines;
    const auto addLine =
        [&](const Eigen::Vector3d &a, const Eigen::Vector3d &b, const std::array<float, 3> &color) {
            for (const Eigen::Vector3d *p : {&a, &b})
                lines.insert(
                    lines.end(),
                    {float(p->x()), float(p->y()), float(p->z()), color[0], color[1], color[2]});
        };
    if (m_document) {
        const BallGraph &graph = m_document->graph();
        const Pose &pose = m_document->pose();
        const std::vector<int> &selection = m_document->selection();
        for (int slot : graph.order()) {
            const Ball &ball = graph.atSlot(slot);
            std::array<float, 4> color = kindColor(ball.kind());
            if (!pose.satisfied[slot])
                color = {0.95f, 0.15f, 0.12f, 1};
            if (std::find(selection.begin(), selection.end(), ball.id) != selection.end())
                color = {1.0f, 0.9f, 0.1f, 1};
            const Eigen::Vector3d &c = pose.centers[slot];
            instances.insert(instances.end(),
                             {float(c.x()),
                              float(c.y()),
                              float(c.z()),
                              float(pose.radii[slot]),
                              color[0],
                              color[1],
                              color[2],
                              color[3]});
            for (int parentSlot : graph.parentSlots(slot))
                if (parentSlot >= 0)
                    addLine(c, pose.centers[parentSlot], {0.1f, 0.1f, 0.12f});
        }
    }
    // Ground grid below the creature, and the world axes at the origin.
    const double spacing = std::pow(10.0, std::floor(std::log10(std::max(m_distance, 1e-3) / 2)));
    const int half = 20;
    const Eigen::Vector3d center(std::round(m_target.x() / spacing) * spacing,
                                 std::round(m_target.y() / spacing) * spacing,
                                 m_groundZ);
    for (int i = -half; i <= half; ++i) {
        const std::array<float, 3> color = i == 0 ? std::array<float, 3>{0.45f, 0.45f, 0.48f}
                                                  : std::array<float, 3>{0.36f, 0.36f, 0.39f};
        addLine(center + Eigen::Vector3d(i * spacing, -half * spacing, 0),
                center + Eigen::Vector3d(i * spacing, half * spacing, 0),
                color);
        addLine(center + Eigen::Vector3d(-half * spacing, i * spacing, 0),
                center + Eigen::Vector3d(half * spacing, i * spacing, 0),
                color);
    }
    const double axis = 3 * spacing;
    addLine(Eigen::Vector3d::Zero(), Eigen::Vector3d(axis, 0, 0), {0.9f, 0.2f, 0.2f});
    addLine(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, axis, 0), {0.2f, 0.8f, 0.2f});
    addLine(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, axis), {0.25f, 0.4f, 1.0f});

    m_instances.bind();
    m_instances.allocate(instances.data(), int(instances.size() * sizeof(float)));
    m_instanceCount = int(instances.size() / 8);
    m_lines.bind();
    m_lines.allocate(lines.data(), int(lines.size() * sizeof(float)));
    m_lineVertexCount = int(lines.size() / 6);
}

void Viewport::paintMessage(const QString &text)
{
    QPainter painter(this);
    painter.fillRect(rect(), QColor(60, 60, 66));
    painter.setPen(Qt::white);
    painter.drawText(rect().adjusted(20, 20, -20, -20), Qt::AlignCenter | Qt::TextWordWrap, text);
}

void Viewport::paintGL()
{
    if (!m_glReady) {
        paintMessage(m_error.isEmpty() ? tr("The 3D view is not available.") : m_error);
        return;
    }
    // The grid follows the camera, so any redraw may need fresh buffers; they are small.
    rebuildBuffers();
    m_dirty = false;
    glClearColor(0.24f, 0.25f, 0.28f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    const QMatrix4x4 view = viewMatrix();
    const QMatrix4x4 viewProjection = projectionMatrix() * view;

    m_lineProgram->bind();
    m_lineProgram->setUniformValue("viewProjection", viewProjection);
    m_lineVao.bind();
    glDrawArrays(GL_LINES, 0, m_lineVertexCount);
    m_lineVao.release();

    if (m_instanceCount > 0) {
        m_sphereProgram->bind();
        m_sphereProgram->setUniformValue("viewProjection", viewProjection);
        m_sphereProgram->setUniformValue("view", view);
        m_sphereVao.bind();
        glDrawElementsInstanced(
            GL_TRIANGLES, m_sphereIndexCount, GL_UNSIGNED_INT, nullptr, m_instanceCount);
        m_sphereVao.release();
    }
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
    switch (m_gesture) {
    case Gesture::None:
        return;
    case Gesture::Orbit:
        m_yaw -= 0.4 * delta.x();
        m_pitch = std::clamp(m_pitch + 0.4 * delta.y(), -89.0, 89.0);
        markDirty();
        return;
    case Gesture::Pan: {
        const Eigen::Vector3d forward = (m_target - eye()).normalized();
        const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
        const Eigen::Vector3d up = right.cross(forward);
        const double scale = 2 * m_distance * std::tan(qDegreesToRadians(kFieldOfView / 2))
                             / std::max(1, height());
        m_target += scale * (-delta.x() * right + delta.y() * up);
        markDirty();
        return;
    }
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
    const std::optional<Eigen::Vector3d> target
        = intersectPlane(rayAt(pos), m_dragPlanePoint, (m_target - eye()).normalized());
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
    m_distance *= std::pow(0.999, event->angleDelta().y());
    m_distance = std::clamp(m_distance, 1e-3, 1e6);
    markDirty();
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
