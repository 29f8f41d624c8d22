#pragma once

#include "views/picking.h"
#include "views/viewcamera.h"
#include "views/viewportrenderer.h"

#include "model/document.h"

#include <QOpenGLWidget>
#include <QPointer>

#include <memory>

namespace nereid {

/// The 3D view: a ViewportRenderer showing the document's pose (balls coloured by kind, struts
/// between linked pairs, a ground grid and axes) and, in the skin modes, the live skin. Orbit
/// (left or Alt+left drag on empty space), pan (middle/right drag, Alt+Shift+left), zoom
/// (wheel); a click picks a ball, dragging it poses it through Document::perform (Shift+drag:
/// radius). Redraws only when something changed, and sends the GPU only the balls that changed.
/// Without a usable OpenGL context it paints a message instead.
class Viewport : public QOpenGLWidget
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

    DisplayMode displayMode() const { return m_displayMode; }
    void setDisplayMode(DisplayMode mode);
    /// The skin mesh to show in the skin modes (the newest one built; nullptr: none).
    void setSkin(std::shared_ptr<const SkinGeometry> skin);
    bool hasSkin() const { return m_skin != nullptr; }

    /// Frames the selected balls (all when none is selected) / all balls.
    void frameSelection();
    void frameAll();

    const ViewCamera &camera() const { return m_camera; }
    /// Widget coordinates of world point \a p, and the ray through widget point \a pos.
    QPointF project(const Eigen::Vector3d &p) const;
    Ray rayAt(const QPointF &pos) const;

    /// Frames painted so far, and bytes the last ball update sent to the GPU (for tests).
    int paintCount() const { return m_paintCount; }
    qint64 lastUploadBytes() const { return m_renderer.lastUploadBytes(); }

    QSize sizeHint() const override { return {800, 600}; }

signals:
    void displayModeChanged(nereid::DisplayMode mode);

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
    void paintMessage(const QString &text);
    void frameBalls(const std::vector<int> &ids);
    void updateGround();
    void markBallsDirty();
    void syncCameraSize() const;

    QPointer<Document> m_document;
    QString m_error;
    mutable ViewCamera m_camera; ///< its size follows the widget's
    ViewportRenderer m_renderer;
    DisplayMode m_displayMode = DisplayMode::Balls;
    std::shared_ptr<const SkinGeometry> m_skin;
    bool m_ballsDirty = true;
    bool m_skinDirty = true;
    int m_paintCount = 0;

    // Interaction.
    Gesture m_gesture = Gesture::None;
    QPointF m_pressPos;
    QPointF m_lastPos;
    int m_dragBall = -1;
    Eigen::Vector3d m_dragPlanePoint = Eigen::Vector3d::Zero();
    double m_dragStartRadius = 1;
    int m_dragKey = 0;
    bool m_dragMoved = false;
};

} // namespace nereid
