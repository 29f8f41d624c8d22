#include "model/balltreemodel.h"

#include "model/commands/keyedits.h"
#include "model/document.h"

#include <QDataStream>
#include <QIODevice>
#include <QMimeData>

#include <algorithm>

namespace nereid {

namespace {

const std::vector<int> kNoChildren;

/// Whether applying \a change can move, add or remove rows (not just change their data).
bool isStructural(const GraphChange &change)
{
    for (const BallChange &entry : change.balls) {
        if (!entry.isReplacement())
            return true;
        if (entry.before->primaryParent() != entry.after->primaryParent())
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
        connect(m_document, &Document::documentReset, this, &BallTreeModel::resetModel);
        connect(m_document, &Document::frameChanged, this, &BallTreeModel::onPoseChanged);
    }
    rebuild();
    endResetModel();
}

void BallTreeModel::resetModel()
{
    beginResetModel();
    rebuild();
    endResetModel();
}

void BallTreeModel::rebuild()
{
    m_children.clear();
    m_row.clear();
    m_parent.clear();
    if (!m_document)
        return;
    const BallGraph &graph = m_document->graph();
    m_children[-1];
    for (int slot : graph.order()) {
        const Ball &ball = graph.atSlot(slot);
        std::vector<int> &siblings = m_children[ball.primaryParent()];
        m_row[ball.id] = static_cast<int>(siblings.size());
        m_parent[ball.id] = ball.primaryParent();
        siblings.push_back(ball.id);
    }
}

void BallTreeModel::onChanged(const GraphChange &change)
{
    if (isStructural(change))
        sync();
    // Names, kinds and radii of the balls the change replaced.
    for (const BallChange &entry : change.balls) {
        const QModelIndex first = indexOfBall(entry.id, NameColumn);
        if (first.isValid() && m_document->graph().contains(entry.id))
            emit dataChanged(first, first.siblingAtColumn(RadiusColumn));
    }
}

void BallTreeModel::renumber(int parentId)
{
    const std::vector<int> &siblings = m_children[parentId];
    for (std::size_t i = 0; i < siblings.size(); ++i)
        m_row[siblings[i]] = static_cast<int>(i);
}

void BallTreeModel::forget(int id)
{
    const auto it = m_children.find(id);
    if (it != m_children.end()) {
        const std::vector<int> children = std::move(it->second);
        m_children.erase(it);
        for (int child : children)
            forget(child);
    }
    m_row.erase(id);
    m_parent.erase(id);
}

int BallTreeModel::destinationRow(int parentId,
                                  int id,
                                  const std::unordered_map<int, int> &rank) const
{
    // Before the first sibling already there that comes later in the graph's order.
    const std::vector<int> &siblings = childrenOf(parentId);
    const int mine = rank.at(id);
    for (std::size_t i = 0; i < siblings.size(); ++i) {
        const auto it = rank.find(siblings[i]);
        const Ball *sibling = m_document->graph().find(siblings[i]);
        if (it != rank.end() && sibling && sibling->primaryParent() == parentId
            && it->second > mine)
            return static_cast<int>(i);
    }
    return static_cast<int>(siblings.size());
}

void BallTreeModel::sync()
{
    const BallGraph &graph = m_document->graph();
    // Where every ball belongs: its rank among the children of its primary parent.
    std::unordered_map<int, std::vector<int>> target;
    target[-1];
    std::unordered_map<int, int> rank;
    for (int slot : graph.order()) {
        const Ball &ball = graph.atSlot(slot);
        std::vector<int> &siblings = target[ball.primaryParent()];
        rank[ball.id] = static_cast<int>(siblings.size());
        siblings.push_back(ball.id);
    }

    // Parents first, so a ball's new parent has its row already and is never inside the moved
    // ball's subtree (the graph is acyclic).
    for (int slot : graph.evaluationOrder()) {
        const Ball &ball = graph.atSlot(slot);
        const int parentId = ball.primaryParent();
        const auto cached = m_parent.find(ball.id);
        if (cached == m_parent.end()) {
            const int row = destinationRow(parentId, ball.id, rank);
            beginInsertRows(indexOfBall(parentId), row, row);
            std::vector<int> &siblings = m_children[parentId];
            siblings.insert(siblings.begin() + row, ball.id);
            m_parent[ball.id] = parentId;
            renumber(parentId);
            endInsertRows();
        } else if (cached->second != parentId) {
            const int oldParent = cached->second;
            const int oldRow = m_row.at(ball.id);
            const int row = destinationRow(parentId, ball.id, rank);
            if (!beginMoveRows(
                    indexOfBall(oldParent), oldRow, oldRow, indexOfBall(parentId), row)) {
                resetModel(); // cannot happen for an acyclic graph; stay correct regardless
                return;
            }
            std::vector<int> &from = m_children[oldParent];
            from.erase(from.begin() + oldRow);
            std::vector<int> &to = m_children[parentId];
            to.insert(to.begin() + row, ball.id);
            m_parent[ball.id] = parentId;
            renumber(oldParent);
            renumber(parentId);
            endMoveRows();
        }
    }

    // Removed balls: every survivor has moved out of their subtrees, so removing the topmost
    // removed ball of each subtree takes exactly the removed ones.
    std::vector<int> gone;
    for (const auto &[id, parentId] : m_parent)
        if (!graph.contains(id) && (parentId < 0 || graph.contains(parentId)))
            gone.push_back(id);
    for (int id : gone) {
        const int parentId = m_parent.at(id);
        const int row = m_row.at(id);
        beginRemoveRows(indexOfBall(parentId), row, row);
        std::vector<int> &siblings = m_children[parentId];
        siblings.erase(siblings.begin() + row);
        forget(id);
        renumber(parentId);
        endRemoveRows();
    }

    // Order among siblings, where an edit changed it (a ball taking another's place).
    for (const auto &[parentId, wanted] : target) {
        std::vector<int> &siblings = m_children[parentId];
        for (std::size_t i = 0; i < wanted.size() && siblings != wanted; ++i) {
            if (siblings[i] == wanted[i])
                continue;
            const auto from = std::find(siblings.begin() + i, siblings.end(), wanted[i]);
            const int fromRow = static_cast<int>(from - siblings.begin());
            const QModelIndex parent = indexOfBall(parentId);
            beginMoveRows(parent, fromRow, fromRow, parent, static_cast<int>(i));
            std::rotate(siblings.begin() + i, from, from + 1);
            renumber(parentId);
            endMoveRows();
        }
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
    const auto it = m_parent.find(ballId(child));
    if (it == m_parent.end() || it->second < 0)
        return QModelIndex();
    return indexOfBall(it->second);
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
    // The model moved the rows itself; the view must not remove the dragged rows on its own.
    Q_UNUSED(any);
    return false;
}

} // namespace nereid
