#pragma once

#include <QAbstractItemModel>
#include <QPointer>

#include <unordered_map>
#include <vector>

namespace nereid {

class Document;
struct GraphChange;

/// The outliner's item model: the forest of primary parents (roots are the balls without
/// parents, children in document order), with columns name, kind and radius. Editing a name or
/// radius, or dropping balls onto another (re-parenting), pushes a command through the Document.
/// Index internal ids are ball ids. Edits and their undo update the tree incrementally (rows
/// inserted, removed and moved, data changed), so views keep their expansion, selection and
/// persistent indexes; only replacing the whole document resets the model.
class BallTreeModel : public QAbstractItemModel
{
    Q_OBJECT

public:
    enum Column { NameColumn, KindColumn, RadiusColumn, ColumnCount };
    /// Item data role holding the ball id (an int).
    static constexpr int BallIdRole = Qt::UserRole + 1;
    static constexpr const char *kMimeType = "application/x-nereid-ball-ids";

    explicit BallTreeModel(QObject *parent = nullptr);

    Document *document() const { return m_document; }
    /// Shows \a document (nullptr: nothing), disconnecting the previous one.
    void setDocument(Document *document);

    /// The index of ball \a id in \a column; invalid when there is no such ball.
    QModelIndex indexOfBall(int id, int column = 0) const;
    /// The ball id of \a index, or -1.
    static int ballId(const QModelIndex &index);

    QModelIndex index(int row,
                      int column,
                      const QModelIndex &parent = QModelIndex()) const override;
    QModelIndex parent(const QModelIndex &child) const override;
    int rowCount(const QModelIndex &parent = QModelIndex()) const override;
    int columnCount(const QModelIndex &parent = QModelIndex()) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;

    Qt::DropActions supportedDropActions() const override;
    QStringList mimeTypes() const override;
    QMimeData *mimeData(const QModelIndexList &indexes) const override;
    bool canDropMimeData(const QMimeData *data,
                         Qt::DropAction action,
                         int row,
                         int column,
                         const QModelIndex &parent) const override;
    bool dropMimeData(const QMimeData *data,
                      Qt::DropAction action,
                      int row,
                      int column,
                      const QModelIndex &parent) override;

private:
    void rebuild();
    void onChanged(const GraphChange &change);
    /// Brings the cached forest to the graph's with row moves, inserts and removals.
    void sync();
    int destinationRow(int parentId, int id, const std::unordered_map<int, int> &rank) const;
    void renumber(int parentId);
    void forget(int id);
    void resetModel();
    void onPoseChanged();
    const std::vector<int> &childrenOf(int parentId) const;
    static std::vector<int> decodeIds(const QMimeData *data);

    QPointer<Document> m_document;
    std::unordered_map<int, std::vector<int>> m_children; ///< by parent id; -1: the roots
    std::unordered_map<int, int> m_row;                   ///< row of each ball under its parent
    // The primary parent of each ball as the rows show it: parent() answers from here, so the
    // model describes its own rows while it catches up with a graph that changed already.
    std::unordered_map<int, int> m_parent;
};

} // namespace nereid
