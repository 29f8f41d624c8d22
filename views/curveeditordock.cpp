#include "views/curveeditordock.h"

#include "views/curveeditorwidget.h"

#include <QHeaderView>
#include <QPainter>
#include <QPixmap>
#include <QSplitter>
#include <QTreeWidget>

namespace nereid {

namespace {

constexpr int kRefRole = Qt::UserRole + 1;

QString displayName(Dof dof)
{
    switch (dof) {
    case Dof::Theta1:
        return QStringLiteral("θ1");
    case Dof::Theta2:
        return QStringLiteral("θ2");
    case Dof::Phi:
        return QStringLiteral("φ");
    case Dof::Radius:
        return QStringLiteral("radius");
    case Dof::TranslationX:
        return QStringLiteral("translation x");
    case Dof::TranslationY:
        return QStringLiteral("translation y");
    case Dof::TranslationZ:
        return QStringLiteral("translation z");
    case Dof::Rotation:
        return QStringLiteral("rotation (keys)");
    }
    return QString();
}

QIcon swatch(const QColor &color)
{
    QPixmap pixmap(12, 12);
    pixmap.fill(color);
    return QIcon(pixmap);
}

} // namespace

CurveEditorDock::CurveEditorDock(TimeAxis *axis, QWidget *parent)
    : QDockWidget(tr("Curve Editor"), parent)
    , m_list(new QTreeWidget)
    , m_editor(new CurveEditorWidget(axis))
{
    setObjectName(QStringLiteral("CurveEditorDock"));
    m_list->setObjectName(QStringLiteral("curveChannelList"));
    m_list->setColumnCount(2);
    m_list->setHeaderLabels({tr("Channel"), tr("Lock")});
    m_list->header()->setStretchLastSection(false);
    m_list->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_list->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    m_list->setToolTip(
        tr("Check a channel to show its curve; check Lock to protect it from edits"));
    auto *splitter = new QSplitter;
    splitter->addWidget(m_list);
    splitter->addWidget(m_editor);
    splitter->setStretchFactor(1, 1);
    splitter->setSizes({180, 600});
    setWidget(splitter);
    connect(m_list, &QTreeWidget::itemChanged, this, [this] {
        if (!m_rebuilding)
            applyChecks();
    });
}

void CurveEditorDock::setDocument(Document *document)
{
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    m_editor->setDocument(document);
    m_shownBalls.clear();
    if (m_document) {
        connect(m_document, &Document::selectionChanged, this, &CurveEditorDock::rebuild);
        connect(m_document, &Document::documentReset, this, [this] {
            m_hidden.clear();
            m_locked.clear();
            m_shownBalls.clear();
            rebuild();
            m_editor->frameAll();
        });
        connect(m_document, &Document::changed, this, [this] {
            // A kind change (triplet, delete) changes the channel list.
            rebuild();
        });
    }
    rebuild();
}

void CurveEditorDock::rebuild()
{
    if (!m_document)
        return;
    const std::vector<int> selection = m_document->selection();
    // Rebuild the tree only when the balls or their kinds changed; otherwise refresh colours.
    std::vector<int> signature;
    for (int id : selection)
        if (const Ball *ball = m_document->graph().find(id)) {
            signature.push_back(id);
            signature.push_back(int(ball->kind()));
        }
    const bool same = signature == m_shownBalls;
    m_shownBalls = signature;
    m_rebuilding = true;
    if (!same) {
        m_list->clear();
        for (int id : selection) {
            const Ball *ball = m_document->graph().find(id);
            if (!ball)
                continue;
            auto *ballItem = new QTreeWidgetItem(m_list);
            ballItem->setText(0,
                              ball->name.isEmpty() ? tr("ball %1").arg(id)
                                                   : tr("%1 (%2)").arg(ball->name).arg(id));
            ballItem->setFlags(Qt::ItemIsEnabled);
            for (Dof dof : channelDofs(ball->kind())) {
                const ChannelRef ref{id, dof};
                auto *item = new QTreeWidgetItem(ballItem);
                item->setText(0, displayName(dof));
                item->setData(0, kRefRole, QVariant::fromValue(QPoint(id, int(dof))));
                item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable);
                item->setCheckState(0, m_hidden.count(ref) ? Qt::Unchecked : Qt::Checked);
                if (dof != Dof::Rotation)
                    item->setCheckState(1, m_locked.count(ref) ? Qt::Checked : Qt::Unchecked);
            }
            ballItem->setExpanded(true);
        }
    }
    m_rebuilding = false;
    applyChecks();
}

void CurveEditorDock::applyChecks()
{
    std::vector<ChannelRef> shown;
    for (int b = 0; b < m_list->topLevelItemCount(); ++b) {
        QTreeWidgetItem *ballItem = m_list->topLevelItem(b);
        for (int c = 0; c < ballItem->childCount(); ++c) {
            QTreeWidgetItem *item = ballItem->child(c);
            const QPoint data = item->data(0, kRefRole).toPoint();
            const ChannelRef ref{data.x(), Dof(data.y())};
            if (item->checkState(0) == Qt::Checked) {
                m_hidden.erase(ref);
                shown.push_back(ref);
            } else {
                m_hidden.insert(ref);
            }
            if (item->checkState(1) == Qt::Checked)
                m_locked.insert(ref);
            else
                m_locked.erase(ref);
        }
    }
    m_editor->setChannels(shown, m_locked);
    m_rebuilding = true;
    for (int b = 0; b < m_list->topLevelItemCount(); ++b) {
        QTreeWidgetItem *ballItem = m_list->topLevelItem(b);
        for (int c = 0; c < ballItem->childCount(); ++c) {
            QTreeWidgetItem *item = ballItem->child(c);
            const QPoint data = item->data(0, kRefRole).toPoint();
            item->setIcon(0, swatch(m_editor->colorOf({data.x(), Dof(data.y())})));
        }
    }
    m_rebuilding = false;
}

void CurveEditorDock::setChannelVisible(const ChannelRef &ref, bool visible)
{
    if (visible)
        m_hidden.erase(ref);
    else
        m_hidden.insert(ref);
    m_shownBalls.clear();
    rebuild();
}

void CurveEditorDock::setChannelLocked(const ChannelRef &ref, bool locked)
{
    if (locked)
        m_locked.insert(ref);
    else
        m_locked.erase(ref);
    m_shownBalls.clear();
    rebuild();
}

} // namespace nereid
