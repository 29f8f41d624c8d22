#include "views/propertiesdock.h"

#include "model/commands/keyedits.h"
#include "model/document.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QToolButton>

#include <Eigen/Geometry>

namespace nereid {

namespace {

/// Merge keys of property edits: consecutive edits of one DOF (spin box steps) are one undo step.
constexpr int kPropertyMergeBase = 1'000'000;

/// The rotation of a root as angles about x, y, z (degrees), with R = Rz · Ry · Rx.
Eigen::Vector3d eulerDegrees(const Eigen::Quaterniond &q)
{
    const Eigen::Vector3d zyx = q.toRotationMatrix().eulerAngles(2, 1, 0);
    return Eigen::Vector3d(zyx[2], zyx[1], zyx[0]) * 180.0 / M_PI;
}

Eigen::Quaterniond quaternionFromEuler(const Eigen::Vector3d &degrees)
{
    const Eigen::Vector3d r = degrees * M_PI / 180.0;
    return Eigen::Quaterniond(Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ())
                              * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY())
                              * Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()));
}

bool isAnimated(const Ball &ball, Dof dof)
{
    return dof == Dof::Rotation ? ball.rotation.isAnimated() : ball.channel(dof)->isAnimated();
}

} // namespace

PropertiesDock::PropertiesDock(QWidget *parent)
    : QDockWidget(tr("Properties"), parent)
    , m_panel(new QWidget)
    , m_form(new QFormLayout(m_panel))
    , m_kindLabel(new QLabel)
    , m_parentsLabel(new QLabel)
{
    setObjectName(QStringLiteral("PropertiesDock"));
    m_form->addRow(tr("Kind"), m_kindLabel);
    m_form->addRow(tr("Parents"), m_parentsLabel);
    auto *scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setWidget(m_panel);
    setWidget(scroll);
    rebuild();
}

void PropertiesDock::setDocument(Document *document)
{
    if (m_document)
        m_document->disconnect(this);
    m_document = document;
    if (m_document) {
        connect(m_document, &Document::selectionChanged, this, &PropertiesDock::rebuild);
        connect(m_document, &Document::documentReset, this, &PropertiesDock::rebuild);
        connect(m_document, &Document::poseChanged, this, &PropertiesDock::refresh);
    }
    rebuild();
}

QDoubleSpinBox *PropertiesDock::spinBox(Dof dof, int component) const
{
    for (const Row &row : m_rows)
        if (row.dof == dof && row.component == component)
            return row.spinBox;
    return nullptr;
}

void PropertiesDock::rebuild()
{
    while (m_form->rowCount() > 2)
        m_form->removeRow(2);
    m_rows.clear();
    const Ball *ball = m_document ? m_document->graph().find(m_document->currentBall()) : nullptr;
    m_shownBall = ball ? ball->id : -1;
    m_shownKind = ball ? static_cast<int>(ball->kind()) : -1;
    if (!ball) {
        m_kindLabel->setText(tr("(no ball selected)"));
        m_parentsLabel->clear();
        return;
    }
    struct Spec
    {
        Dof dof;
        int component;
        QString label;
        double minimum, maximum;
    };
    std::vector<Spec> specs;
    switch (ball->kind()) {
    case BallKind::Ball0:
        specs = {{Dof::TranslationX, 0, tr("Translation x"), -1e6, 1e6},
                 {Dof::TranslationY, 0, tr("Translation y"), -1e6, 1e6},
                 {Dof::TranslationZ, 0, tr("Translation z"), -1e6, 1e6},
                 {Dof::Rotation, 0, tr("Rotation x (°)"), -360, 360},
                 {Dof::Rotation, 1, tr("Rotation y (°)"), -360, 360},
                 {Dof::Rotation, 2, tr("Rotation z (°)"), -360, 360}};
        break;
    case BallKind::Ball1:
        specs = {{Dof::Theta1, 0, tr("θ1 (°)"), -1e4, 1e4},
                 {Dof::Theta2, 0, tr("θ2 (°)"), -1e4, 1e4}};
        break;
    case BallKind::Ball2:
        specs = {{Dof::Phi, 0, tr("φ (°)"), -1e4, 1e4}};
        break;
    case BallKind::Ball3:
        break;
    }
    specs.push_back({Dof::Radius, 0, tr("Radius"), 1e-4, 1e6});
    for (const Spec &spec : specs) {
        auto *spin = new QDoubleSpinBox;
        spin->setRange(spec.minimum, spec.maximum);
        spin->setDecimals(4);
        spin->setSingleStep(
            spec.dof == Dof::Radius || spec.component > 0 || spec.dof <= Dof::TranslationZ ? 0.05
                                                                                           : 1.0);
        if (spec.dof == Dof::Rotation)
            spin->setSingleStep(1.0);
        spin->setKeyboardTracking(false);
        spin->setToolTip(tr("%1 at the current frame").arg(dofName(spec.dof)));
        auto *key = new QToolButton;
        key->setToolTip(tr("Key or un-key %1 at the current frame").arg(dofName(spec.dof)));
        key->setVisible(spec.component == 0);
        auto *label = new QLabel(spec.label);
        auto *line = new QWidget;
        auto *layout = new QHBoxLayout(line);
        layout->setContentsMargins(0, 0, 0, 0);
        layout->addWidget(spin, 1);
        layout->addWidget(key);
        m_form->addRow(label, line);
        m_rows.push_back({spec.dof, spec.component, label, spin, key});
        const Row row = m_rows.back();
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, row](double value) {
            commit(row, value);
        });
        connect(key, &QToolButton::clicked, this, [this, dof = spec.dof] { toggleKey(dof); });
    }
    if (ball->kind() == BallKind::Ball3)
        m_form->addRow(tr("Side"), new QLabel(ball->side > 0 ? tr("+1") : tr("−1")));
    refresh();
}

void PropertiesDock::refresh()
{
    const Ball *ball = m_document ? m_document->graph().find(m_document->currentBall()) : nullptr;
    if ((ball ? ball->id : -1) != m_shownBall
        || (ball ? static_cast<int>(ball->kind()) : -1) != m_shownKind) {
        rebuild();
        return;
    }
    if (!ball)
        return;
    m_kindLabel->setText(tr("%1 (ball %2)").arg(kindName(ball->kind())).arg(ball->id));
    QStringList parents;
    for (int id : ball->parents) {
        const Ball *parent = m_document->graph().find(id);
        parents << (parent && !parent->name.isEmpty() ? tr("%1 (%2)").arg(parent->name).arg(id)
                                                      : QString::number(id));
    }
    m_parentsLabel->setText(parents.isEmpty() ? tr("none (a root)") : parents.join(u", "));
    const double frame = m_document->frame();
    const Eigen::Vector3d euler = eulerDegrees(ball->rotation.evaluate(frame));
    for (const Row &row : m_rows) {
        const QSignalBlocker blocker(row.spinBox);
        if (row.dof == Dof::Rotation)
            row.spinBox->setValue(euler[row.component]);
        else
            row.spinBox->setValue(ball->channel(row.dof)->evaluate(frame));
        const bool animated = isAnimated(*ball, row.dof);
        const bool keyed = hasKeyAtFrame(m_document->scene(), ball->id, row.dof);
        QFont font = row.label->font();
        font.setBold(keyed);
        row.label->setFont(font);
        row.label->setText(row.label->text().remove(QStringLiteral(" ◆"))
                           + (animated ? QStringLiteral(" ◆") : QString()));
        row.keyButton->setText(keyed ? tr("Un-key") : tr("Key"));
    }
}

void PropertiesDock::commit(const Row &row, double value)
{
    if (!m_document)
        return;
    const Scene &scene = m_document->scene();
    const int id = m_shownBall;
    const bool autoKey = m_document->isAutoKey();
    const int mergeKey = kPropertyMergeBase + static_cast<int>(row.dof) * 4 + row.component;
    if (row.dof == Dof::Rotation) {
        Eigen::Vector3d euler;
        for (int i = 0; i < 3; ++i)
            euler[i] = spinBox(Dof::Rotation, i)->value();
        euler[row.component] = value;
        m_document->perform(setRotation(scene, id, quaternionFromEuler(euler), autoKey),
                            tr("Set Rotation"),
                            mergeKey);
    } else {
        m_document->perform(setDof(scene, id, row.dof, value, autoKey),
                            tr("Set %1").arg(dofName(row.dof)),
                            mergeKey);
    }
    refresh(); // a refused value snaps back
}

void PropertiesDock::toggleKey(Dof dof)
{
    if (!m_document)
        return;
    const bool keyed = hasKeyAtFrame(m_document->scene(), m_shownBall, dof);
    m_document->perform(nereid::toggleKey(m_document->scene(), m_shownBall, dof),
                        keyed ? tr("Remove Key") : tr("Add Key"));
}

} // namespace nereid
