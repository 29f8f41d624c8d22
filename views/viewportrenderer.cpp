#include "views/viewportrenderer.h"

#include "views/drawingorigin.h"

#include <QOpenGLContext>

#include <algorithm>
#include <cmath>
#include <limits>

namespace nereid {

namespace {

// Sphere impostors: each ball is a point sprite or a quad covering its silhouette, and the
// fragment shader intersects the eye ray through the pixel with the sphere, so silhouette,
// shading and depth are exact at any zoom. Most balls are points: one vertex instead of a quad's
// four, which spares a software rasteriser (whose vertex stage and set-up run on one thread)
// part of its work. A ball too large for the largest point, reaching off screen (a point whose
// centre is off screen may be dropped) or near the near plane is drawn as a quad instead.

// What both ball vertex shaders start with: the ball's attributes, and the per-ball terms the
// fragment shader takes from them.
const char *kBallVertexCommon = R"(#version 330 core
layout(location = 1) in vec4 sphere;   // world center, radius
layout(location = 2) in vec4 color;
uniform mat4 view;
uniform mat4 projection;
flat out vec3 viewCenter;
flat out float inverseRadius;
flat out float centerTerm;
flat out vec4 fragColor;
void passBall() {
    viewCenter = (view * vec4(sphere.xyz, 1.0)).xyz;
    inverseRadius = 1.0 / sphere.w;
    centerTerm = dot(viewCenter, viewCenter) - sphere.w * sphere.w;
    fragColor = color;
}
)";

// The quad faces the eye, in front of the sphere, just large enough for its silhouette.
const char *kSphereVertexShader = R"(
layout(location = 0) in vec2 corner;   // -1..1, one of the quad's four
uniform float nearPlane;
void main() {
    passBall();
    float radius = sphere.w;
    float d = length(viewCenter);
    if (d <= radius * 1.0001) {          // the eye is inside: skip the ball
        gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
        return;
    }
    vec3 axis = viewCenter / d;
    vec3 helper = abs(axis.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 right = normalize(cross(axis, helper));
    vec3 up = cross(right, axis);
    // The plane in front of the sphere, and the radius of the tangent cone there.
    float t = max(d - radius, nearPlane * 1.001);
    float halfSize = t * radius / sqrt(d * d - radius * radius);
    vec3 viewPosition = axis * t + (corner.x * right + corner.y * up) * halfSize;
    gl_Position = projection * vec4(viewPosition, 1.0);
})";

// The point is centred on the projected centre and sized by sphereScreenHalfSize() (see
// spherescreenbounds.cpp for the formula); the renderer draws as points only balls clear of the
// near plane, wholly on screen and well under the largest point size.
const char *kPointVertexShader = R"(
uniform vec2 pixelScale;               // width / 2 * P00, height / 2 * P11
float silhouetteSlope(float offset, float depth, float radius) {
    float clearance = offset * offset + depth * depth - radius * radius;
    float t = abs(offset) / depth;
    float u = radius * inversesqrt(clearance);
    return u * (1.0 + t * t) / (1.0 - t * u);
}
void main() {
    passBall();
    float radius = sphere.w;
    float depth = -viewCenter.z;
    float halfSize = max(silhouetteSlope(viewCenter.x, depth, radius) * pixelScale.x,
                         silhouetteSlope(viewCenter.y, depth, radius) * pixelScale.y);
    gl_PointSize = 2.0 * halfSize + 2.0;
    // Moved along its eye ray to the sphere's front: the same place on screen, and a depth no
    // farther than any the fragment shader writes (which it declares).
    gl_Position = projection * vec4(viewCenter * ((depth - radius) / depth), 1.0);
})";

// Kept cheap, as it runs for every covered pixel of every ball (on a software rasteriser that
// is most of a frame): per-ball constants come from the vertex shader, the highlight's power
// is five squarings, and the depth uses only the projection's two z terms. The depth written
// is never nearer than the quad's or point's (both touch the sphere's front), which lets a GPU
// keep its early depth test.
const char *kSphereFragmentShader = R"(#version 330 core
#extension GL_ARB_conservative_depth : enable
#ifdef GL_ARB_conservative_depth
layout(depth_greater) out float gl_FragDepth;
#endif
flat in vec3 viewCenter;
flat in float inverseRadius;
flat in float centerTerm;   // |center|^2 - radius^2
flat in vec4 fragColor;
uniform vec2 depthTerms;    // projection(2,2) and projection(2,3)
uniform vec4 rayTransform;  // window position to the eye ray's slope: scale (xy), offset (zw)
out vec4 outColor;
const vec3 light = normalize(vec3(0.3, 0.5, 1.0));
void main() {
    vec3 direction = normalize(vec3(gl_FragCoord.xy * rayTransform.xy + rayTransform.zw, -1.0));
    float b = dot(direction, viewCenter);
    float discriminant = b * b - centerTerm;
    if (discriminant < 0.0)
        discard;
    vec3 hit = direction * (b - sqrt(discriminant));
    vec3 n = (hit - viewCenter) * inverseRadius;
    float diffuse = max(dot(n, light), 0.0);
    float specular = max(dot(reflect(-light, n), -direction), 0.0);
    specular *= specular;
    specular *= specular;
    specular *= specular;
    specular *= specular;
    specular *= specular;
    outColor = vec4(fragColor.rgb * (0.25 + 0.75 * diffuse) + vec3(0.35 * specular), 1.0);
    gl_FragDepth = 0.5 - 0.5 * (depthTerms.x + depthTerms.y / hit.z);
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

const char *kSkinVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 view;
uniform mat4 projection;
out vec3 viewNormal;
out vec3 viewPosition;
void main() {
    vec4 p = view * vec4(position, 1.0);
    viewPosition = p.xyz;
    viewNormal = mat3(view) * normal;
    gl_Position = projection * p;
})";

const char *kSkinFragmentShader = R"(#version 330 core
in vec3 viewNormal;
in vec3 viewPosition;
uniform vec4 color;
uniform bool unlit;
out vec4 outColor;
void main() {
    if (unlit) {
        outColor = color;
        return;
    }
    vec3 n = normalize(viewNormal);
    if (!gl_FrontFacing)
        n = -n;
    vec3 light = normalize(vec3(0.3, 0.5, 1.0));
    float diffuse = max(dot(n, light), 0.0);
    float specular = pow(max(dot(reflect(-light, n), normalize(-viewPosition)), 0.0), 24.0);
    outColor = vec4(color.rgb * (0.3 + 0.7 * diffuse) + vec3(0.25 * specular), color.a);
})";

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

void pushLine(std::vector<float> &lines,
              const Eigen::Vector3d &a,
              const Eigen::Vector3d &b,
              const std::array<float, 3> &color)
{
    for (const Eigen::Vector3d *p : {&a, &b})
        lines.insert(lines.end(),
                     {float(p->x()), float(p->y()), float(p->z()), color[0], color[1], color[2]});
}

bool buildProgram(QOpenGLShaderProgram &program,
                  const QByteArray &vertex,
                  const QByteArray &fragment)
{
    return program.addShaderFromSourceCode(QOpenGLShader::Vertex, vertex)
           && program.addShaderFromSourceCode(QOpenGLShader::Fragment, fragment) && program.link();
}

} // namespace

bool ViewportRenderer::initialize(QString *error)
{
    release();
    initializeOpenGLFunctions();
    m_sphereProgram = std::make_unique<QOpenGLShaderProgram>();
    m_pointProgram = std::make_unique<QOpenGLShaderProgram>();
    m_lineProgram = std::make_unique<QOpenGLShaderProgram>();
    m_skinProgram = std::make_unique<QOpenGLShaderProgram>();
    const QByteArray ballCommon(kBallVertexCommon);
    if (!buildProgram(*m_sphereProgram, ballCommon + kSphereVertexShader, kSphereFragmentShader)
        || !buildProgram(*m_pointProgram, ballCommon + kPointVertexShader, kSphereFragmentShader)
        || !buildProgram(*m_lineProgram, kLineVertexShader, kLineFragmentShader)
        || !buildProgram(*m_skinProgram, kSkinVertexShader, kSkinFragmentShader)) {
        if (error)
            *error = m_sphereProgram->log() + m_pointProgram->log() + m_lineProgram->log()
                     + m_skinProgram->log();
        release();
        return false;
    }

    // Each ball is four vertices (the quad's corners, the same sphere and colour on each) in one
    // buffer. Quads are an indexed draw over the balls that need one rather than instances:
    // software rasterisers (llvmpipe) run the vertex stage once per instance, which cost more than
    // all the pixels at 10 000 balls. Points read every fourth vertex of the same buffer.
    GLfloat pointSizes[2] = {1, 1};
    glGetFloatv(GL_POINT_SIZE_RANGE, pointSizes);
    m_maxPointSize = pointSizes[1];
    m_sphereVao.create();
    m_sphereVao.bind();
    m_sphereVertices.buffer.create();
    m_sphereVertices.buffer.setUsagePattern(QOpenGLBuffer::DynamicDraw);
    m_sphereVertices.buffer.bind();
    constexpr int stride = kFloatsPerSphereVertex * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(
        1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void *>(2 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(
        2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void *>(6 * sizeof(float)));
    m_sphereIndices.create();
    m_sphereIndices.bind();
    m_sphereVao.release();
    m_pointVao.create();
    m_pointVao.bind();
    m_sphereVertices.buffer.bind();
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(
        1, 4, GL_FLOAT, GL_FALSE, 4 * stride, reinterpret_cast<void *>(2 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(
        2, 4, GL_FLOAT, GL_FALSE, 4 * stride, reinterpret_cast<void *>(6 * sizeof(float)));
    m_pointIndices.create();
    m_pointIndices.bind();
    m_pointVao.release();

    const auto lineVao = [this](QOpenGLVertexArrayObject &vao, QOpenGLBuffer &buffer) {
        vao.create();
        vao.bind();
        buffer.create();
        buffer.setUsagePattern(QOpenGLBuffer::DynamicDraw);
        buffer.bind();
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1,
                              3,
                              GL_FLOAT,
                              GL_FALSE,
                              6 * sizeof(float),
                              reinterpret_cast<void *>(3 * sizeof(float)));
        vao.release();
    };
    lineVao(m_strutVao, m_struts.buffer);
    lineVao(m_gridVao, m_grid);

    m_skinVao.create();
    m_skinVao.bind();
    m_skinVertices.create();
    m_skinVertices.bind();
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(
        1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void *>(3 * sizeof(float)));
    m_skinIndices.create();
    m_skinIndices.bind();
    m_skinVao.release();

    m_sphereVertices.uploaded.clear();
    m_struts.uploaded.clear();
    m_uploadedQuadBalls.clear();
    m_uploadedPointBalls.clear();
    m_instanceCount = m_strutVertexCount = m_gridVertexCount = 0;
    m_gridKey = {};
    m_skinUploaded = false;
    m_ready = true;
    return true;
}

void ViewportRenderer::release()
{
    if (!m_sphereProgram && !m_ready)
        return;
    m_sphereVao.destroy();
    m_pointVao.destroy();
    m_strutVao.destroy();
    m_gridVao.destroy();
    m_skinVao.destroy();
    m_sphereVertices.buffer.destroy();
    m_sphereIndices.destroy();
    m_pointIndices.destroy();
    m_struts.buffer.destroy();
    m_grid.destroy();
    m_skinVertices.destroy();
    m_skinIndices.destroy();
    m_sphereProgram.reset();
    m_pointProgram.reset();
    m_lineProgram.reset();
    m_skinProgram.reset();
    m_sphereVertices.uploaded.clear();
    m_struts.uploaded.clear();
    m_skinUploaded = false;
    m_ready = false;
}

qint64 ViewportRenderer::upload(MirroredBuffer &target, const std::vector<float> &next)
{
    target.buffer.bind();
    if (next.size() != target.uploaded.size()) {
        target.buffer.allocate(next.data(), int(next.size() * sizeof(float)));
        target.uploaded = next;
        return qint64(next.size() * sizeof(float));
    }
    // Only the span between the first and the last changed float goes to the GPU.
    const auto first = std::mismatch(next.begin(), next.end(), target.uploaded.begin()).first;
    if (first == next.end())
        return 0;
    const auto last = std::mismatch(next.rbegin(), next.rend(), target.uploaded.rbegin()).first;
    const auto begin = std::size_t(first - next.begin());
    const auto end = next.size() - std::size_t(last - next.rbegin());
    std::copy(next.begin() + begin, next.begin() + end, target.uploaded.begin() + begin);
    target.buffer.write(
        int(begin * sizeof(float)), next.data() + begin, int((end - begin) * sizeof(float)));
    return qint64((end - begin) * sizeof(float));
}

void ViewportRenderer::setBalls(const BallGraph &graph,
                                const Pose &pose,
                                const std::vector<int> &selection)
{
    m_selectedSlots.assign(std::size_t(graph.slotCount()), 0);
    for (int id : selection) {
        const int slot = graph.slotOf(id);
        if (slot >= 0)
            m_selectedSlots[std::size_t(slot)] = 1;
    }
    m_nextSphereVertices.clear();
    m_nextStruts.clear();
    m_nextSphereVertices.reserve(std::size_t(graph.size()) * 4 * kFloatsPerSphereVertex);
    Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d high = -low;
    for (int slot : graph.order())
        if (slot < pose.slotCount() && pose.centers[slot].allFinite()) {
            low = low.cwiseMin(pose.centers[slot]);
            high = high.cwiseMax(pose.centers[slot]);
        }
    m_ballOrigin = drawingOrigin(low, high, m_ballOrigin);
    for (int slot : graph.order()) {
        if (slot >= pose.slotCount())
            continue;
        const Ball &ball = graph.atSlot(slot);
        std::array<float, 4> color = kindColor(ball.kind());
        if (!pose.satisfied[slot])
            color = {0.95f, 0.15f, 0.12f, 1};
        if (m_selectedSlots[std::size_t(slot)])
            color = {1.0f, 0.9f, 0.1f, 1};
        const Eigen::Vector3d c = pose.centers[slot] - m_ballOrigin;
        for (const auto &[u, v] :
             {std::pair{-1.0f, -1.0f}, {1.0f, -1.0f}, {-1.0f, 1.0f}, {1.0f, 1.0f}})
            m_nextSphereVertices.insert(m_nextSphereVertices.end(),
                                        {u,
                                         v,
                                         float(c.x()),
                                         float(c.y()),
                                         float(c.z()),
                                         float(pose.radii[slot]),
                                         color[0],
                                         color[1],
                                         color[2],
                                         color[3]});
        // A strut between balls that touch or overlap lies inside them and could only show
        // through where they meet: only links whose balls have come apart are drawn.
        for (int parentSlot : graph.parentSlots(slot))
            if (parentSlot >= 0 && parentSlot < pose.slotCount()
                && (pose.centers[slot] - pose.centers[parentSlot]).norm()
                       > (pose.radii[slot] + pose.radii[parentSlot]) * (1 + 1e-6))
                pushLine(
                    m_nextStruts, c, pose.centers[parentSlot] - m_ballOrigin, {0.1f, 0.1f, 0.12f});
    }
    if (!m_ready)
        return;
    m_lastUploadBytes
        = upload(m_sphereVertices, m_nextSphereVertices) + upload(m_struts, m_nextStruts);
    m_instanceCount = int(m_nextSphereVertices.size() / (4 * kFloatsPerSphereVertex));
    m_strutVertexCount = int(m_nextStruts.size() / 6);
}

void ViewportRenderer::selectImpostors(const QMatrix4x4 &view, const ScreenProjection &screen)
{
    const Eigen::Map<const Eigen::Matrix4f> eyeFromWorld(view.constData());
    const std::vector<float> &vertices = m_sphereVertices.uploaded;
    constexpr std::size_t ballFloats = 4 * kFloatsPerSphereVertex;
    m_pointBalls.clear();
    m_quadBalls.clear();
    for (std::size_t ball = 0; ball < std::size_t(m_instanceCount); ++ball) {
        const float *sphere = vertices.data() + ball * ballFloats + 2;
        const Eigen::Vector3f center
            = (eyeFromWorld * Eigen::Vector4f(sphere[0], sphere[1], sphere[2], 1)).head<3>();
        const ImpostorKind kind = m_pointSprites
                                      ? impostorFor(center, sphere[3], screen, m_maxPointSize)
                                      : ImpostorKind::Quad;
        if (kind == ImpostorKind::Point) {
            m_pointBalls.push_back(quint32(ball));
        } else if (kind == ImpostorKind::Quad) {
            // Two triangles over the ball's four corners.
            const auto base = quint32(4 * ball);
            m_quadBalls.insert(m_quadBalls.end(),
                               {base, base + 1, base + 2, base + 2, base + 1, base + 3});
        }
    }
    const auto send = [](QOpenGLVertexArrayObject &vao,
                         QOpenGLBuffer &buffer,
                         const std::vector<quint32> &next,
                         std::vector<quint32> &uploaded) {
        if (next == uploaded)
            return;
        uploaded = next;
        vao.bind();
        buffer.bind();
        buffer.allocate(next.data(), int(next.size() * sizeof(quint32)));
        vao.release();
    };
    send(m_pointVao, m_pointIndices, m_pointBalls, m_uploadedPointBalls);
    send(m_sphereVao, m_sphereIndices, m_quadBalls, m_uploadedQuadBalls);
}

void ViewportRenderer::drawBalls(const ViewCamera &camera,
                                 const QMatrix4x4 &view,
                                 const QMatrix4x4 &projection)
{
    // The framebuffer's own pixels (device pixels on a high-density screen), as the shaders see
    // them in gl_FragCoord and gl_PointSize.
    GLint viewport[4] = {0, 0, 1, 1};
    glGetIntegerv(GL_VIEWPORT, viewport);
    const float width = float(std::max(viewport[2], 1));
    const float height = float(std::max(viewport[3], 1));
    const float p00 = projection(0, 0);
    const float p11 = projection(1, 1);
    ScreenProjection screen;
    screen.pixelScale = {width / 2 * p00, height / 2 * p11};
    screen.viewportSize = {width, height};
    screen.nearPlane = camera.nearPlane();
    selectImpostors(view, screen);

    const QVector4D rayTransform(2 / (width * p00),
                                 2 / (height * p11),
                                 -(1 + 2 * float(viewport[0]) / width) / p00,
                                 -(1 + 2 * float(viewport[1]) / height) / p11);
    const auto common = [&](QOpenGLShaderProgram &program) {
        program.bind();
        program.setUniformValue("view", view);
        program.setUniformValue("projection", projection);
        program.setUniformValue("depthTerms", projection(2, 2), projection(2, 3));
        program.setUniformValue("rayTransform", rayTransform);
    };
    common(*m_pointProgram);
    m_pointProgram->setUniformValue("pixelScale",
                                    QVector2D(screen.pixelScale.x(), screen.pixelScale.y()));
    glEnable(GL_PROGRAM_POINT_SIZE);
    m_pointVao.bind();
    glDrawElements(GL_POINTS, GLsizei(m_pointBalls.size()), GL_UNSIGNED_INT, nullptr);
    m_pointVao.release();
    glDisable(GL_PROGRAM_POINT_SIZE);
    if (m_quadBalls.empty())
        return;
    common(*m_sphereProgram);
    m_sphereProgram->setUniformValue("nearPlane", camera.nearPlane());
    m_sphereVao.bind();
    glDrawElements(GL_TRIANGLES, GLsizei(m_quadBalls.size()), GL_UNSIGNED_INT, nullptr);
    m_sphereVao.release();
}

void ViewportRenderer::setSkin(std::shared_ptr<const SkinGeometry> skin)
{
    m_skin = std::move(skin);
    m_skinUploaded = false;
}

void ViewportRenderer::updateGrid(const ViewCamera &camera)
{
    // A grid of 40 × 40 cells whose size is a power of ten that suits the zoom, under the
    // creature, centred below the target. Rebuilt only when that changes.
    const double spacing
        = std::pow(10.0, std::floor(std::log10(std::max(camera.distance, 1e-3) / 2)));
    const Eigen::Vector3d center(std::round(camera.target.x() / spacing) * spacing,
                                 std::round(camera.target.y() / spacing) * spacing,
                                 m_groundZ);
    const std::array<double, 4> key{spacing, center.x(), center.y(), center.z()};
    if (key == m_gridKey && m_gridVertexCount > 0)
        return;
    m_gridKey = key;
    // Drawn about its own centre (the balls are drawn about theirs).
    m_gridOrigin = center;
    std::vector<float> lines;
    const int half = 20;
    for (int i = -half; i <= half; ++i) {
        const std::array<float, 3> color = i == 0 ? std::array<float, 3>{0.45f, 0.45f, 0.48f}
                                                  : std::array<float, 3>{0.36f, 0.36f, 0.39f};
        pushLine(lines,
                 Eigen::Vector3d(i * spacing, -half * spacing, 0),
                 Eigen::Vector3d(i * spacing, half * spacing, 0),
                 color);
        pushLine(lines,
                 Eigen::Vector3d(-half * spacing, i * spacing, 0),
                 Eigen::Vector3d(half * spacing, i * spacing, 0),
                 color);
    }
    // The world's axes, at its origin.
    const Eigen::Vector3d o = -m_gridOrigin;
    const double axis = 3 * spacing;
    pushLine(lines, o, o + Eigen::Vector3d(axis, 0, 0), {0.9f, 0.2f, 0.2f});
    pushLine(lines, o, o + Eigen::Vector3d(0, axis, 0), {0.2f, 0.8f, 0.2f});
    pushLine(lines, o, o + Eigen::Vector3d(0, 0, axis), {0.25f, 0.4f, 1.0f});
    m_grid.bind();
    m_grid.allocate(lines.data(), int(lines.size() * sizeof(float)));
    m_gridVertexCount = int(lines.size() / 6);
}

void ViewportRenderer::drawSkin(const ViewCamera &camera,
                                const QMatrix4x4 &projection,
                                bool wireframe,
                                float alpha)
{
    if (!m_skin || m_skin->indices.empty())
        return;
    if (!m_skinUploaded) {
        m_skinVertices.bind();
        m_skinVertices.allocate(m_skin->vertices.data(),
                                int(m_skin->vertices.size() * sizeof(float)));
        m_skinIndices.bind();
        m_skinIndices.allocate(m_skin->indices.data(),
                               int(m_skin->indices.size() * sizeof(quint32)));
        m_skinIndexCount = int(m_skin->indices.size());
        m_skinUploaded = true;
    }
    m_skinProgram->bind();
    m_skinProgram->setUniformValue("view", camera.viewMatrix(m_skin->origin));
    m_skinProgram->setUniformValue("projection", projection);
    m_skinProgram->setUniformValue("unlit", wireframe);
    m_skinProgram->setUniformValue("color",
                                   wireframe ? QVector4D(0.1f, 0.9f, 0.8f, 1)
                                             : QVector4D(0.86f, 0.55f, 0.50f, alpha));
    m_skinVao.bind();
    if (wireframe)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    const bool translucent = alpha < 1;
    if (translucent) {
        glEnable(GL_BLEND);
        // The framebuffer's alpha stays 1: the widget is composited with it (premultiplied).
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
        glDepthMask(GL_FALSE);
    }
    glDrawElements(GL_TRIANGLES, m_skinIndexCount, GL_UNSIGNED_INT, nullptr);
    if (translucent) {
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
    }
    if (wireframe)
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    m_skinVao.release();
}

void ViewportRenderer::render(const ViewCamera &camera)
{
    glClearColor(0.24f, 0.25f, 0.28f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!m_ready)
        return;
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    // Each buffer holds its points relative to its own origin, and is drawn with the view
    // matrix of that origin.
    const QMatrix4x4 view = camera.viewMatrix(m_ballOrigin);
    const QMatrix4x4 projection = camera.projectionMatrix();

    updateGrid(camera);
    m_lineProgram->bind();
    m_lineProgram->setUniformValue("viewProjection", projection * camera.viewMatrix(m_gridOrigin));
    m_gridVao.bind();
    glDrawArrays(GL_LINES, 0, m_gridVertexCount);
    m_gridVao.release();

    const bool showBalls = m_mode != DisplayMode::Skin;
    if (showBalls && m_strutVertexCount > 0) {
        m_lineProgram->setUniformValue("viewProjection", projection * view);
        m_strutVao.bind();
        glDrawArrays(GL_LINES, 0, m_strutVertexCount);
        m_strutVao.release();
    }
    if (showBalls && m_instanceCount > 0)
        drawBalls(camera, view, projection);
    switch (m_mode) {
    case DisplayMode::Balls:
        break;
    case DisplayMode::Skin:
        drawSkin(camera, projection, false, 1.0f);
        break;
    case DisplayMode::Both:
        drawSkin(camera, projection, false, 0.45f);
        break;
    case DisplayMode::Wireframe:
        drawSkin(camera, projection, true, 1.0f);
        break;
    }
}

} // namespace nereid
