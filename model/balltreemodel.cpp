#include "model/balltreemodel.h"

#include "model/commands/keyedits.h"
#include "model/document.h"

#include <QDataStream>
#include <QIODevice>
#include <QMimeData>

namespace nereid {

namespace {

const std::vector<int> kNoChildren;

/// Whether applying \a change can change the forest or the names (not just DOF values).
bool isStructural(const GraphChange &change)
{
    for (const BallChange &entry : change.balls) {
        if (!entry.isReplacement())
            return true;
        if (entry.before->primaryParent() != entry.after->primaryParent()
            || entry.before->parents.size() != entry.after->parents.size())
            return true;
    }
    return false;
}

} // namespace

BallTreeModel::BallTreeModel(QObject *parent)
    : QAbstractItemModel(parent)
{}

void BallTreeModel::setDocument(Document *document)
{
    if (m_document == document)
        return;
    beginResetModel();
    if (m_document)
        m_document->disconnect(this);
    m_document = document;
    if (m_document) {
        connect(m_document, &Document::changed, this, &BallTreeModel::onChanged);
        connect(m_document, &Document::documentReset, this, [this] {
            beginResetModel();
            rebuild();
            endResetModel();
        });
        connect(m_document, &Document::frameChanged, this, &BallTreeModel::onPoseChanged);
    }
    rebuild();
    endResetModel();
}

void BallTreeModel::rebuild()
{
    m_children.clear();
    m_row.clear();
    if (!m_document)
        return;
    const BallGraph &graph = m_document->graph();
    m_children[-1];
    for (int slot : graph.order()) {
        const Ball &ball = graph.atSlot(slot);
        std::vector<int> &siblings = m_children[ball.primaryParent()];
        m_row[ball.id] = static_cast<int>(siblings.size());
        siblings.push_back(ball.id);
    }
}

void BallTreeModel::onChanged(const GraphChange &change)
{
    if (isStructural(change)) {
        beginResetModel();
        rebuild();
        endResetModel();
        return;
    }
    for (const BallChange &entry : change.balls) {
        const QModelIndex first = indexOfBall(entry.id, NameColumn);
        if (first.isValid())
            emit dataChanged(first, first.siblingAtColumn(RadiusColumn));
    }
}

void BallTreeModel::onPoseChanged()
{
    // An animated radius differs from frame to frame.
    for (const auto &[parentId, children] : m_children) {
        if (children.empty())
            continue;
        const QModelIndex parentIndex = indexOfBall(parentId);
        emit dataChanged(index(0, RadiusColumn, parentIndex),
                         index(static_cast<int>(children.size()) - 1, RadiusColumn, parentIndex),
                         {Qt::DisplayRole});
    }
}

const std::vector<int> &BallTreeModel::childrenOf(int parentId) const
{
    const auto it = m_children.find(parentId);
    return it == m_children.end() ? kNoChildren : it->second;
}

QModelIndex BallTreeModel::indexOfBall(int id, int column) const
{
    const auto it = m_row.find(id);
    if (it == m_row.end())
        return QModelIndex();
    return createIndex(it->second, column, static_cast<quintptr>(id));
}

int BallTreeModel::ballId(const QModelIndex &index)
{
    return index.isValid() ? static_cast<int>(index.internalId()) : -1;
}

QModelIndex BallTreeModel::index(int row, int column, const QModelIndex &parent) const
{
    if (column < 0 || column >= ColumnCount || row < 0)
        return QModelIndex();
    if (parent.isValid() && parent.column() != 0)
        return QModelIndex();
    const std::vector<int> &children = childrenOf(parent.isValid() ? ballId(parent) : -1);
    if (row >= static_cast<int>(children.size()))
        return QModelIndex();
    return createIndex(row, column, static_cast<quintptr>(children[row]));
}

QModelIndex BallTreeModel::parent(const QModelIndex &child) const
{
    if (!child.isValid() || !m_document)
        return QModelIndex();
    const Ball *ball = m_document->graph().find(ballId(child));
    if (!ball || ball->primaryParent() < 0)
        return QModelIndex();
    return indexOfBall(ball->primaryParent());
}

int BallTreeModel::rowCount(const QModelIndex &parent) const
{
    if (parent.isValid() && parent.column() != 0)
        return 0;
    return static_cast<int>(childrenOf(parent.isValid() ? ballId(parent) : -1).size());
}

int BallTreeModel::columnCount(const QModelIndex &) const
{
    return ColumnCount;
}

QVariant BallTreeModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || !m_document)
        return QVariant();
    const int id = ballId(index);
    const Ball *ball = m_document->graph().find(id);
    if (!ball)
        return QVariant();
    if (role == BallIdRole)
        return id;
    if (role == Qt::ToolTipRole)
        return tr("Ball %1 (%2)").arg(id).arg(kindName(ball->kind()));
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return QVariant();
    switch (index.column()) {
    case NameColumn:
        if (role == Qt::EditRole)
            return ball->name;
        return ball->name.isEmpty() ? tr("ball %1").arg(id) : ball->name;
    case KindColumn:
        return kindName(ball->kind());
    case RadiusColumn: {
        const int slot = m_document->graph().slotOf(id);
        return m_document->pose().radii[slot];
    }
    default:
        return QVariant();
    }
}

QVariant BallTreeModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QVariant();
    switch (section) {
    case NameColumn:
        return tr("Name");
    case KindColumn:
        return tr("Kind");
    case RadiusColumn:
        return tr("Radius");
    default:
        return QVariant();
    }
}

Qt::ItemFlags BallTreeModel::flags(const QModelIndex &index) const
{
    if (!index.isValid())
        return Qt::ItemIsDropEnabled;
    Qt::ItemFlags result
        = Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled | Qt::ItemIsDropEnabled;
    if (index.column() == NameColumn || index.column() == RadiusColumn)
        result |= Qt::ItemIsEditable;
    return result;
}

bool BallTreeModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    if (!index.isValid() || !m_document || role != Qt::EditRole)
        return false;
    const int id = ballId(index);
    if (index.column() == NameColumn)
        return !m_document->perform(renameBall(m_document->scene(), id, value.toString()),
                                    tr("Rename Ball"));
    if (index.column() == RadiusColumn) {
        bool ok = false;
        const double radius = value.toDouble(&ok);
        if (!ok)
            return false;
        return !m_document->perform(
            setDof(m_document->scene(), id, Dof::Radius, radius, m_document->isAutoKey()),
            tr("Set Radius"));
    }
    return false;
}

Qt::DropActions BallTreeModel::supportedDropActions() const
{
    return Qt::MoveAction;
}

QStringList BallTreeModel::mimeTypes() const
{
    return {QString::fromLatin1(kMimeType)};
}

QMimeData *BallTreeModel::mimeData(const QModelIndexList &indexes) const
{
    QByteArray bytes;
    QDataStream stream(&bytes, QIODevice::WriteOnly);
    std::vector<int> ids;
    for (const QModelIndex &index : indexes) {
        const int id = ballId(index);
        if (id >= 0 && std::find(ids.begin(), ids.end(), id) == ids.end())
            ids.push_back(id);
    }
    for (int id : ids)
        stream << qint32(id);
    auto *data = new QMimeData;
    data->setData(QString::fromLatin1(kMimeType), bytes);
    return data;
}

std::vector<int> BallTreeModel::decodeIds(const QMimeData *data)
{
    std::vector<int> ids;
    if (!data || !data->hasFormat(QString::fromLatin1(kMimeType)))
        return ids;
    QDataStream stream(data->data(QString::fromLatin1(kMimeType)));
    while (!stream.atEnd()) {
        qint32 id = -1;
        stream >> id;
        ids.push_back(id);
    }
    return ids;
}

bool BallTreeModel::canDropMimeData(
    const QMimeData *data, Qt::DropAction action, int, int, const QModelIndex &parent) const
{
    return action == Qt::MoveAction && parent.isValid() && !decodeIds(data).empty();
}

bool BallTreeModel::dropMimeData(
    const QMimeData *data, Qt::DropAction action, int row, int column, const QModelIndex &parent)
{
    if (!m_document || !canDropMimeData(data, action, row, column, parent))
        return false;
    const int newParent = ballId(parent);
    bool any = false;
    for (int id : decodeIds(data)) {
        const auto refusal = m_document->perform(reparentBall(m_document->scene(), id, newParent),
                                                 tr("Re-parent Ball"));
        any = any || !refusal;
    }
    // The model rebuilt itself; the view must not remove the dragged rows on its own.
    Q_UNUSED(any);
    return false;
}

} // namespace nereid
