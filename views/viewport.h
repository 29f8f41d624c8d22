#pragma once

#include "views/picking.h"

#include "model/document.h"

#include <QMatrix4x4>
#include <QOpenGLBuffer>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QOpenGLWidget>
#include <QPointer>

#include <memory>

namespace nereid {

/// The 3D view (OpenGL 3.3 core): balls as instanced shaded spheres coloured by kind, struts
/// between linked pairs, a ground grid and axes. Orbit (left or Alt+left drag on empty space),
/// pan (middle/right drag, Alt+Shift+left), zoom (wheel); a click picks a ball, dragging it poses
/// it through Document::perform (Shift+drag: radius). Redraws only when something changed.
/// Without a usable OpenGL context it paints a message instead.
class Viewport : public QOpenGLWidget, protected QOpenGLExtraFunctions
{
    Q_OBJECT

public:
    explicit Viewport(QWidget *parent = nullptr);
    ~Viewport() override;

    /// Whether this system can create an OpenGL 3.3 core context at all.
    static bool isOpenGLAvailable();

    void setDocument(Document *document);
    Document *document() const { return m_document; }

    /// Why drawing failed (empty while it works).
    QString errorMessage() const { return m_error; }

    /// Frames the selected balls (all when none is selected) / all balls.
    void frameSelection();
    void frameAll();

    /// Widget coordinates of world point \a p, and the ray through widget point \a pos.
    QPointF project(const Eigen::Vector3d &p) const;
    Ray rayAt(const QPointF &pos) const;

    QSize sizeHint() const override { return {800, 600}; }

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;

private:
    enum class Gesture { None, Orbit, Pan, PoseBall, ResizeBall };

    void releaseGl();
    void rebuildBuffers();
    void paintMessage(const QString &text);
    void frameBalls(const std::vector<int> &ids);
    void updateGround();
    QMatrix4x4 viewMatrix() const;
    QMatrix4x4 projectionMatrix() const;
    Eigen::Vector3d eye() const;
    void markDirty();

    QPointer<Document> m_document;
    QString m_error;
    bool m_glReady = false;

    // Camera: orbit about m_target, z up.
    Eigen::Vector3d m_target = Eigen::Vector3d::Zero();
    double m_yaw = -60;  ///< degrees about z
    double m_pitch = 20; ///< degrees above the ground plane
    double m_distance = 15;
    double m_groundZ = 0;

    // Interaction.
    Gesture m_gesture = Gesture::None;
    QPointF m_pressPos;
    QPointF m_lastPos;
    int m_dragBall = -1;
    Eigen::Vector3d m_dragPlanePoint = Eigen::Vector3d::Zero();
    double m_dragStartRadius = 1;
    int m_dragKey = 0;
    bool m_dragMoved = false;

    // GL resources (see initializeGL / releaseGl).
    std::unique_ptr<QOpenGLShaderProgram> m_sphereProgram;
    std::unique_ptr<QOpenGLShaderProgram> m_lineProgram;
    QOpenGLVertexArrayObject m_sphereVao;
    QOpenGLVertexArrayObject m_lineVao;
    QOpenGLBuffer m_sphereVertices{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer m_sphereIndices{QOpenGLBuffer::IndexBuffer};
    QOpenGLBuffer m_instances{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer m_lines{QOpenGLBuffer::VertexBuffer};
    int m_sphereIndexCount = 0;
    int m_instanceCount = 0;
    int m_lineVertexCount = 0;
    bool m_dirty = true;
};

} // namespace nereid
