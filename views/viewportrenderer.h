#pragma once

#include "model/ballgraph.h"
#include "model/pose.h"
#include "views/spherescreenbounds.h"
#include "views/viewcamera.h"

#include <QOpenGLBuffer>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>

#include <array>
#include <memory>
#include <vector>

namespace nereid {

/// What the viewport draws: the balls (with struts between linked pairs), the skin, both (the
/// skin translucent over the balls) or the balls under the skin's wireframe.
enum class DisplayMode { Balls, Skin, Both, Wireframe };

/// A skin mesh ready to draw: per vertex position (relative to `origin`) then normal (6
/// floats), and triangles.
struct SkinGeometry
{
    std::vector<float> vertices;
    std::vector<quint32> indices;
    Eigen::Vector3d origin = Eigen::Vector3d::Zero(); ///< the world point of position 0
};

/// Draws a posed ball graph (and optionally its skin) with OpenGL 3.3 core into whatever
/// framebuffer is bound: balls as ray-cast sphere impostors (point sprites, or quads for the few
/// too large or too close for a point; exact silhouette and depth either way), struts between
/// linked balls that have come apart and a ground grid as lines. GPU buffers are kept between frames:
/// setBalls() uploads only the range of ball vertices and struts that changed, with one
/// glBufferSubData each, so a redraw that changes nothing uploads nothing. No widget: the
/// Viewport and the benchmark both drive it. Every function needs the renderer's context current.
class ViewportRenderer : protected QOpenGLExtraFunctions
{
public:
    ViewportRenderer() = default;
    ViewportRenderer(const ViewportRenderer &) = delete;
    ViewportRenderer &operator=(const ViewportRenderer &) = delete;

    /// Creates shaders and buffers; false (and \a error) when the context cannot do it.
    bool initialize(QString *error);
    /// Frees every GL resource (safe to call twice); initialize() may be called again after it.
    void release();
    bool isReady() const { return m_ready; }

    /// Takes the balls' placement, kind colours and the selection highlight.
    void setBalls(const BallGraph &graph, const Pose &pose, const std::vector<int> &selection);
    /// The skin to draw in the skin modes (nullptr: none yet).
    void setSkin(std::shared_ptr<const SkinGeometry> skin);
    void setDisplayMode(DisplayMode mode) { m_mode = mode; }
    DisplayMode displayMode() const { return m_mode; }
    /// Whether balls that fit a point sprite are drawn as one (the default); off, every ball is
    /// a quad (the reference the tests compare with).
    void setPointSprites(bool on) { m_pointSprites = on; }
    /// Height of the ground grid.
    void setGroundZ(double z) { m_groundZ = z; }

    /// Clears and draws one frame seen by \a camera (the caller sets the GL viewport).
    void render(const ViewCamera &camera);

    /// Bytes sent to the GPU by the last setBalls() (for tests and the benchmark).
    qint64 lastUploadBytes() const { return m_lastUploadBytes; }
    int instanceCount() const { return m_instanceCount; }

private:
    /// A buffer whose contents the CPU keeps a copy of, so an update can send only what changed.
    struct MirroredBuffer
    {
        QOpenGLBuffer buffer{QOpenGLBuffer::VertexBuffer};
        std::vector<float> uploaded;
    };
    static constexpr int kFloatsPerSphereVertex = 10; ///< corner (2), sphere (4), colour (4)

    qint64 upload(MirroredBuffer &target, const std::vector<float> &next);
    /// Sorts this frame's balls into points, quads and those wholly off screen, and uploads the
    /// point and quad index lists that changed.
    void selectImpostors(const QMatrix4x4 &view, const ScreenProjection &screen);
    void drawBalls(const ViewCamera &camera, const QMatrix4x4 &view, const QMatrix4x4 &projection);
    void updateGrid(const ViewCamera &camera);
    void drawSkin(const ViewCamera &camera,
                  const QMatrix4x4 &projection,
                  bool wireframe,
                  float alpha);

    bool m_ready = false;
    DisplayMode m_mode = DisplayMode::Balls;
    double m_groundZ = 0;

    std::unique_ptr<QOpenGLShaderProgram> m_sphereProgram; ///< quads
    std::unique_ptr<QOpenGLShaderProgram> m_pointProgram;
    std::unique_ptr<QOpenGLShaderProgram> m_lineProgram;
    std::unique_ptr<QOpenGLShaderProgram> m_skinProgram;
    QOpenGLVertexArrayObject m_sphereVao; ///< the quads' corners, indexed by m_sphereIndices
    QOpenGLVertexArrayObject m_pointVao;  ///< every fourth vertex of the same buffer
    QOpenGLVertexArrayObject m_strutVao;
    QOpenGLVertexArrayObject m_gridVao;
    QOpenGLVertexArrayObject m_skinVao;
    MirroredBuffer m_sphereVertices;
    QOpenGLBuffer m_sphereIndices{QOpenGLBuffer::IndexBuffer};
    QOpenGLBuffer m_pointIndices{QOpenGLBuffer::IndexBuffer};
    MirroredBuffer m_struts;
    QOpenGLBuffer m_grid{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer m_skinVertices{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer m_skinIndices{QOpenGLBuffer::IndexBuffer};

    // CPU-side scratch reused frame to frame, so setBalls() allocates nothing once warm.
    std::vector<float> m_nextSphereVertices;
    std::vector<float> m_nextStruts;
    std::vector<char> m_selectedSlots;
    std::vector<quint32> m_quadBalls;          ///< this frame's quad corner indices
    std::vector<quint32> m_uploadedQuadBalls;  ///< the ones m_sphereIndices holds
    std::vector<quint32> m_pointBalls;         ///< this frame's point balls
    std::vector<quint32> m_uploadedPointBalls; ///< the ones m_pointIndices holds

    int m_instanceCount = 0; ///< balls in the sphere buffer
    float m_maxPointSize = 1;
    bool m_pointSprites = true;
    int m_strutVertexCount = 0;
    int m_gridVertexCount = 0;
    std::array<double, 4> m_gridKey{}; ///< spacing and centre the grid buffer was made for
    // The world points the balls' and struts' buffers and the grid's hold their points
    // relative to (drawingOrigin()).
    Eigen::Vector3d m_ballOrigin = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_gridOrigin = Eigen::Vector3d::Zero();
    qint64 m_lastUploadBytes = 0;

    std::shared_ptr<const SkinGeometry> m_skin;
    bool m_skinUploaded = false;
    int m_skinIndexCount = 0;
};

} // namespace nereid
