#include "views/swimcycledialog.h"

#include "model/document.h"
#include "model/swimedit.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

namespace nereid {

namespace {

constexpr SwimStyle kStyles[] = {SwimStyle::Anguilliform,
                                 SwimStyle::Carangiform,
                                 SwimStyle::Thunniform,
                                 SwimStyle::OctopusArm,
                                 SwimStyle::JellyfishBell};

QString styleTitle(SwimStyle style)
{
    switch (style) {
    case SwimStyle::Anguilliform:
        return SwimCycleDialog::tr("Anguilliform (eel: the whole body waves)");
    case SwimStyle::Carangiform:
        return SwimCycleDialog::tr("Carangiform (fish: the rear third)");
    case SwimStyle::Thunniform:
        return SwimCycleDialog::tr("Thunniform (tuna: mostly the tail)");
    case SwimStyle::OctopusArm:
        return SwimCycleDialog::tr("Octopus arm (a bend from base to tip)");
    case SwimStyle::JellyfishBell:
        return SwimCycleDialog::tr("Jellyfish bell (pulse, then rest)");
    }
    return QString();
}

QString settingsKey(const char *name)
{
    return QStringLiteral("swimCycleDialog/") + QLatin1String(name);
}

QDoubleSpinBox *spinBox(double min, double max, double step, int decimals, const QString &tip)
{
    auto *box = new QDoubleSpinBox;
    box->setRange(min, max);
    box->setSingleStep(step);
    box->setDecimals(decimals);
    box->setToolTip(tip);
    return box;
}

} // namespace

SwimCycleDialog::SwimCycleDialog(Document *document, int chainStart, QWidget *parent)
    : QDialog(parent)
    , m_document(document)
    , m_chainStart(chainStart)
    , m_chainLabel(new QLabel)
    , m_style(new QComboBox)
    , m_dof(new QComboBox)
    , m_byPeriod(new QRadioButton(tr("&Period")))
    , m_bySpeed(new QRadioButton(tr("From s&peed")))
    , m_period(spinBox(2, 10000, 1, 1, tr("Frames per swim cycle")))
    , m_speed(spinBox(0.01, 100, 0.1, 2, tr("Swimming speed in body lengths per second")))
    , m_strouhal(spinBox(0.2,
                         0.4,
                         0.01,
                         2,
                         tr("Strouhal number f·A/U (0.2–0.4 for efficient swimmers); with the "
                            "speed and the tail's swing it sets the period")))
    , m_derived(new QLabel)
    , m_amplitude(spinBox(0.01,
                          0.6,
                          0.01,
                          3,
                          tr("Peak sideways swing of the tail, in body lengths (about 0.2 for "
                             "fish)")))
    , m_wavelength(spinBox(
          0.1, 10, 0.05, 2, tr("Length of the body wave, in body lengths (eel 0.65, fish 1)")))
    , m_keys(new QSpinBox)
    , m_start(spinBox(-100000, 100000, 1, 1, tr("The frame the cycle starts at")))
    , m_message(new QLabel)
{
    setObjectName(QStringLiteral("SwimCycleDialog"));
    setWindowTitle(tr("Swim Cycle"));

    // The chain: the start ball and its first one-parent children to the tip.
    if (m_document)
        m_chain = swimChainBalls(m_document->graph(), m_chainStart);
    const auto ballName = [this](int id) {
        const Ball *ball = m_document ? m_document->graph().find(id) : nullptr;
        return ball && !ball->name.isEmpty() ? tr("%1 \"%2\"").arg(id).arg(ball->name)
                                             : QString::number(id);
    };
    if (m_chain.empty())
        m_chainLabel->setText(tr("Ball %1 has no chain of one-parent balls to bend. Select a ball "
                                 "that starts a chain (an arm, a tail).")
                                  .arg(ballName(m_chainStart)));
    else
        m_chainLabel->setText(tr("From ball %1 to the tip, ball %2: %n ball(s), %3 units long",
                                 nullptr,
                                 int(m_chain.size()))
                                  .arg(ballName(m_chain.front()), ballName(m_chain.back()))
                                  .arg(bodyLength(), 0, 'g', 3));
    m_chainLabel->setObjectName(QStringLiteral("swimChainLabel"));
    m_chainLabel->setWordWrap(true);

    for (SwimStyle style : kStyles)
        m_style->addItem(styleTitle(style), int(style));
    m_style->setObjectName(QStringLiteral("swimStyle"));
    m_style->setToolTip(tr("The kind of swimming; choosing one fills in its preset values"));
    m_dof->addItem(tr("θ2: side to side"), int(Dof::Theta2));
    m_dof->addItem(tr("θ1: up and down"), int(Dof::Theta1));
    m_dof->setObjectName(QStringLiteral("swimDof"));
    m_dof->setToolTip(tr("Which joint angle of each ball the wave bends"));
    m_keys->setRange(3, 64);
    m_keys->setToolTip(tr("Keys per cycle on every joint (the last repeats the first)"));
    m_keys->setObjectName(QStringLiteral("swimKeys"));
    m_period->setObjectName(QStringLiteral("swimPeriod"));
    m_speed->setObjectName(QStringLiteral("swimSpeed"));
    m_strouhal->setObjectName(QStringLiteral("swimStrouhal"));
    m_amplitude->setObjectName(QStringLiteral("swimAmplitude"));
    m_wavelength->setObjectName(QStringLiteral("swimWavelength"));
    m_start->setObjectName(QStringLiteral("swimStart"));
    m_byPeriod->setToolTip(tr("Give the cycle's length in frames"));
    m_bySpeed->setToolTip(tr("Derive the period from a speed and a Strouhal number"));
    m_period->setSuffix(tr(" frames"));
    m_speed->setSuffix(tr(" lengths/s"));
    m_amplitude->setSuffix(tr(" lengths"));
    m_wavelength->setSuffix(tr(" lengths"));

    auto *form = new QFormLayout;
    form->addRow(tr("Chain:"), m_chainLabel);
    form->addRow(tr("&Style:"), m_style);
    form->addRow(tr("&Bends:"), m_dof);

    auto *timing = new QGroupBox(tr("Timing"));
    auto *grid = new QGridLayout(timing);
    auto *modes = new QButtonGroup(this);
    modes->addButton(m_byPeriod);
    modes->addButton(m_bySpeed);
    grid->addWidget(m_byPeriod, 0, 0);
    grid->addWidget(m_period, 0, 1, 1, 3);
    grid->addWidget(m_bySpeed, 1, 0);
    grid->addWidget(m_speed, 1, 1);
    auto *strouhalLabel = new QLabel(tr("S&trouhal"));
    strouhalLabel->setBuddy(m_strouhal);
    grid->addWidget(strouhalLabel, 1, 2);
    grid->addWidget(m_strouhal, 1, 3);
    grid->addWidget(m_derived, 2, 0, 1, 4);
    m_derived->setObjectName(QStringLiteral("swimDerived"));

    auto *wave = new QFormLayout;
    wave->addRow(tr("Tail &amplitude:"), m_amplitude);
    wave->addRow(tr("&Wavelength:"), m_wavelength);
    wave->addRow(tr("&Keys per cycle:"), m_keys);
    wave->addRow(tr("Start &frame:"), m_start);

    m_message->setObjectName(QStringLiteral("swimMessage"));
    m_message->setWordWrap(true);
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    m_ok = buttons->button(QDialogButtonBox::Ok);
    m_ok->setText(tr("&Generate"));
    m_ok->setToolTip(tr("Write the swim keys on the chain (one undo step)"));
    QPushButton *preset = buttons->addButton(tr("&Preset Values"), QDialogButtonBox::ResetRole);
    preset->setToolTip(tr("Fill in the chosen style's preset wavelength, amplitude and keys"));
    connect(buttons, &QDialogButtonBox::accepted, this, &SwimCycleDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &SwimCycleDialog::reject);
    connect(preset, &QPushButton::clicked, this, [this] {
        applyPreset(SwimStyle(m_style->currentData().toInt()));
    });

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(timing);
    layout->addLayout(wave);
    layout->addWidget(m_message);
    layout->addStretch(1);
    layout->addWidget(buttons);

    // Defaults: the document's loop and the carangiform preset, then the last values used.
    const double first = m_document ? m_document->firstFrame() : 0;
    const double last = m_document ? m_document->lastFrame() : 48;
    m_period->setValue(std::max(last - first, 2.0));
    m_start->setValue(first);
    m_speed->setValue(1.0);
    m_strouhal->setValue(0.3);
    m_byPeriod->setChecked(true);
    m_style->setCurrentIndex(1);
    applyPreset(SwimStyle::Carangiform);
    restoreSettings();

    connect(m_style, &QComboBox::activated, this, [this] {
        applyPreset(SwimStyle(m_style->currentData().toInt()));
    });
    for (QDoubleSpinBox *box : {m_period, m_speed, m_strouhal, m_amplitude, m_wavelength})
        connect(box, &QDoubleSpinBox::valueChanged, this, &SwimCycleDialog::updateDerived);
    connect(m_keys, &QSpinBox::valueChanged, this, &SwimCycleDialog::updateDerived);
    connect(m_byPeriod, &QRadioButton::toggled, this, &SwimCycleDialog::updateDerived);
    connect(m_style, &QComboBox::currentIndexChanged, this, &SwimCycleDialog::updateDerived);
    updateDerived();
    if (m_chain.empty()) {
        m_ok->setEnabled(false);
        showMessage(tr("Nothing to bend from here."), true);
    }
}

SwimCycleDialog::~SwimCycleDialog() = default;

double SwimCycleDialog::bodyLength() const
{
    if (!m_document || m_chain.empty())
        return 0;
    double length = 0;
    swimChainGeometry(m_document->graph(), m_chain, &length);
    return length;
}

void SwimCycleDialog::applyPreset(SwimStyle style)
{
    const SwimParameters preset = swimPreset(style);
    m_style->setCurrentIndex(m_style->findData(int(style)));
    m_wavelength->setValue(preset.wavelength);
    m_amplitude->setValue(preset.tailAmplitude);
    m_keys->setValue(preset.keysPerCycle);
    updateDerived();
}

SwimParameters SwimCycleDialog::parameters() const
{
    SwimParameters params;
    params.style = SwimStyle(m_style->currentData().toInt());
    params.startFrame = m_start->value();
    params.tailAmplitude = m_amplitude->value();
    params.wavelength = m_wavelength->value();
    params.keysPerCycle = m_keys->value();
    params.period = m_period->value();
    if (m_bySpeed->isChecked())
        params.period = periodFromStrouhal(m_strouhal->value(),
                                           m_speed->value(),
                                           params.tailAmplitude,
                                           m_document ? m_document->fps() : 24);
    return params;
}

Dof SwimCycleDialog::dof() const
{
    return Dof(m_dof->currentData().toInt());
}

QString SwimCycleDialog::message() const
{
    return m_message->text();
}

void SwimCycleDialog::showMessage(const QString &text, bool error)
{
    m_message->setText(text);
    m_message->setStyleSheet(error ? QStringLiteral("color: #c0392b;") : QString());
    // A wrapped refusal needs more height than the dialog had: show all of it.
    if (error && isVisible())
        adjustSize();
}

void SwimCycleDialog::updateDerived()
{
    const bool bySpeed = m_bySpeed->isChecked();
    m_period->setEnabled(!bySpeed);
    m_speed->setEnabled(bySpeed);
    m_strouhal->setEnabled(bySpeed);
    // The bell pulses in place: it has no travelling wave.
    m_wavelength->setEnabled(SwimStyle(m_style->currentData().toInt()) != SwimStyle::JellyfishBell);
    const SwimParameters params = parameters();
    const double fps = m_document ? m_document->fps() : 24;
    m_derived->setText(tr("One cycle: %1 frames, %2 s (%3 Hz at %4 fps)")
                           .arg(params.period, 0, 'f', 1)
                           .arg(params.period / fps, 0, 'f', 2)
                           .arg(fps / params.period, 0, 'f', 2)
                           .arg(fps));
    // A stale refusal would describe other values.
    if (!m_chain.empty())
        showMessage(QString(), false);
}

bool SwimCycleDialog::apply()
{
    if (!m_document || m_chain.empty())
        return false;
    const SwimParameters params = parameters();
    const QString name = QString::fromLatin1(swimStyleName(params.style));
    const EditResult edit = generateSwimCycle(m_document->scene(), m_chainStart, params, dof());
    const std::optional<Refusal> refusal
        = m_document->perform(edit, tr("Swim Cycle (%1)").arg(name));
    if (refusal) {
        const QString text = tr("Refused: %1. Nothing was changed; try a smaller amplitude, a "
                                "longer wavelength or a chain that starts further out.")
                                 .arg(refusal->reason);
        showMessage(text, true);
        emit refused(refusal->reason);
        return false;
    }
    saveSettings();
    return true;
}

void SwimCycleDialog::accept()
{
    if (apply())
        QDialog::accept();
}

void SwimCycleDialog::done(int result)
{
    QSettings().setValue(settingsKey("geometry"), saveGeometry());
    QDialog::done(result);
}

void SwimCycleDialog::restoreSettings()
{
    QSettings settings;
    restoreGeometry(settings.value(settingsKey("geometry")).toByteArray());
    if (!settings.contains(settingsKey("style")))
        return;
    const int index = m_style->findData(settings.value(settingsKey("style")).toInt());
    if (index >= 0)
        m_style->setCurrentIndex(index);
    const int dofIndex = m_dof->findData(settings.value(settingsKey("dof")).toInt());
    if (dofIndex >= 0)
        m_dof->setCurrentIndex(dofIndex);
    (settings.value(settingsKey("bySpeed")).toBool() ? m_bySpeed : m_byPeriod)->setChecked(true);
    const auto restore = [&](QDoubleSpinBox *box, const char *key) {
        if (settings.contains(settingsKey(key)))
            box->setValue(settings.value(settingsKey(key)).toDouble());
    };
    restore(m_period, "period");
    restore(m_speed, "speed");
    restore(m_strouhal, "strouhal");
    restore(m_amplitude, "amplitude");
    restore(m_wavelength, "wavelength");
    m_keys->setValue(settings.value(settingsKey("keys"), m_keys->value()).toInt());
}

void SwimCycleDialog::saveSettings() const
{
    QSettings settings;
    settings.setValue(settingsKey("style"), m_style->currentData());
    settings.setValue(settingsKey("dof"), m_dof->currentData());
    settings.setValue(settingsKey("bySpeed"), m_bySpeed->isChecked());
    settings.setValue(settingsKey("period"), m_period->value());
    settings.setValue(settingsKey("speed"), m_speed->value());
    settings.setValue(settingsKey("strouhal"), m_strouhal->value());
    settings.setValue(settingsKey("amplitude"), m_amplitude->value());
    settings.setValue(settingsKey("wavelength"), m_wavelength->value());
    settings.setValue(settingsKey("keys"), m_keys->value());
}

} // namespace nereid
