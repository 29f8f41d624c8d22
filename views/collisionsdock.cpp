#include "views/collisionsdock.h"

#include "model/collisions.h"
#include "model/document.h"
#include "model/kinematics.h"

#include <QCoreApplication>
#include <QLabel>
#include <QListWidget>
#include <QProgressDialog>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <memory>

namespace nereid {

namespace {

// Ball-frames above which the check shows a progress dialog.
constexpr double kProgressWork = 200000;

enum Role { FrameRole = Qt::UserRole, FirstBallRole, SecondBallRole };

} // namespace

CollisionsDock::CollisionsDock(QWidget *parent)
    : QDockWidget(tr("Collisions"), parent)
    , m_summary(new QLabel(tr("Animation > Check Animation for Collisions fills this list.")))
    , m_list(new QListWidget)
{
    setObjectName(QStringLiteral("collisionsDock"));
    m_summary->setWordWrap(true);
    m_list->setObjectName(QStringLiteral("collisionsList"));
    auto *body = new QWidget;
    auto *layout = new QVBoxLayout(body);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_summary);
    layout->addWidget(m_list);
    setWidget(body);
    connect(m_list, &QListWidget::itemActivated, this, &CollisionsDock::goTo);
    connect(m_list, &QListWidget::itemClicked, this, &CollisionsDock::goTo);
}

void CollisionsDock::setDocument(Document *document)
{
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    m_list->clear();
    if (m_document)
        // A list about another creature would be wrong; a stale one after edits is only old.
        connect(m_document, &Document::documentReset, this, [this] {
            m_list->clear();
            m_summary->setText(tr("Not checked yet."));
        });
}

int CollisionsDock::checkAnimation()
{
    m_list->clear();
    if (!m_document)
        return 0;
    const BallGraph &graph = m_document->graph();
    const int first = int(std::ceil(m_document->firstFrame()));
    const int last = int(std::floor(m_document->lastFrame()));
    const int frameCount = std::max(0, last - first + 1);

    std::unique_ptr<QProgressDialog> progress;
    if (double(frameCount) * graph.size() > kProgressWork) {
        progress = std::make_unique<QProgressDialog>(
            tr("Checking every frame for collisions…"), tr("Cancel"), 0, frameCount, this);
        progress->setWindowModality(Qt::WindowModal);
        progress->setMinimumDuration(300);
    }
    Pose pose;
    int collidingFrames = 0;
    for (int k = 0; k < frameCount; ++k) {
        if (progress) {
            progress->setValue(k);
            QCoreApplication::processEvents();
            if (progress->wasCanceled()) {
                m_list->clear();
                m_summary->setText(tr("Check cancelled."));
                return -1;
            }
        }
        const int frame = first + k;
        evaluatePoseInto(pose, graph, frame);
        const auto pairs = collidingPairs(graph, pose);
        if (pairs.empty())
            continue;
        ++collidingFrames;
        for (const auto &[a, b] : pairs) {
            auto *item = new QListWidgetItem(
                tr("Frame %1: balls %2 and %3").arg(frame).arg(a).arg(b), m_list);
            item->setData(FrameRole, frame);
            item->setData(FirstBallRole, a);
            item->setData(SecondBallRole, b);
        }
    }
    m_summary->setText(
        collidingFrames == 0
            ? tr("No collisions in frames %1–%2.").arg(first).arg(last)
            : tr("%n frame(s) of %1–%2 with colliding balls:", nullptr, collidingFrames)
                  .arg(first)
                  .arg(last));
    return collidingFrames;
}

void CollisionsDock::goTo(QListWidgetItem *item)
{
    if (!m_document || !item)
        return;
    const int a = item->data(FirstBallRole).toInt();
    const int b = item->data(SecondBallRole).toInt();
    m_document->setFrame(item->data(FrameRole).toDouble());
    if (m_document->graph().contains(a) && m_document->graph().contains(b))
        m_document->setSelection({a, b});
}

} // namespace nereid
