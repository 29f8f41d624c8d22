#pragma once

#include "model/ball.h"

#include "model/document.h"

#include <QDockWidget>
#include <QPointer>

#include <vector>

class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QToolButton;

namespace nereid {

/// The current ball's kind, parents and every DOF at the current frame (angles in degrees).
/// Editing a value pushes a command; animated DOFs are marked (◆, bold when keyed at this frame)
/// and a button keys or un-keys each one at the current frame.
class PropertiesDock : public QDockWidget
{
    Q_OBJECT

public:
    explicit PropertiesDock(QWidget *parent = nullptr);
    void setDocument(Document *document);

    /// The spin box of \a dof (component 0–2 for translation and rotation), or nullptr.
    QDoubleSpinBox *spinBox(Dof dof, int component = 0) const;

private:
    struct Row
    {
        Dof dof;
        int component;
        QLabel *label;
        QDoubleSpinBox *spinBox;
        QToolButton *keyButton;
    };

    void rebuild();
    void refresh();
    void commit(const Row &row, double value);
    void toggleKey(Dof dof);

    QPointer<Document> m_document;
    QWidget *m_panel;
    QFormLayout *m_form;
    QLabel *m_kindLabel;
    QLabel *m_parentsLabel;
    std::vector<Row> m_rows;
    int m_shownBall = -1;
    int m_shownKind = -1;
};

} // namespace nereid
