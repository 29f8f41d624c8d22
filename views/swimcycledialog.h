#pragma once

#include "animation/swimcycle.h"
#include "model/ball.h"

#include <QDialog>
#include <QPointer>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QRadioButton;
class QSpinBox;

namespace nereid {

class Document;

/// Animation ▸ Swim Cycle: writes a travelling-wave swim (model/swimedit.h) on the chain from a
/// ball to its tip. The style preset fills in wavelength, amplitude and keys; the period is
/// given in frames or from a speed and a Strouhal number. OK pushes one undo command; a cycle
/// that collides is refused, the dialog stays open and says at which frame which balls meet.
/// The last values and the dialog's geometry are remembered with QSettings.
class SwimCycleDialog : public QDialog
{
    Q_OBJECT

public:
    SwimCycleDialog(Document *document, int chainStart, QWidget *parent = nullptr);
    ~SwimCycleDialog() override;

    /// The parameters the fields describe, the DOF they bend and the chain's first ball.
    SwimParameters parameters() const;
    Dof dof() const;
    int chainStart() const { return m_chainStart; }

    /// Fills wavelength, amplitude and keys with \a style's preset.
    void applyPreset(SwimStyle style);
    /// Generates and pushes the cycle; false (with the reason shown) when it is refused.
    bool apply();
    /// The refusal or problem shown under the fields (empty when none).
    QString message() const;

    // The fields, for tests.
    QComboBox *styleBox() const { return m_style; }
    QDoubleSpinBox *periodBox() const { return m_period; }
    QDoubleSpinBox *amplitudeBox() const { return m_amplitude; }
    QDoubleSpinBox *wavelengthBox() const { return m_wavelength; }
    QDoubleSpinBox *speedBox() const { return m_speed; }
    QDoubleSpinBox *strouhalBox() const { return m_strouhal; }
    QRadioButton *speedMode() const { return m_bySpeed; }
    QSpinBox *keysBox() const { return m_keys; }
    QPushButton *okButton() const { return m_ok; }

    void accept() override;
    void done(int result) override;

signals:
    /// The cycle was refused for \a reason (also in message()).
    void refused(const QString &reason);

private:
    void updateDerived();
    void showMessage(const QString &text, bool error);
    void restoreSettings();
    void saveSettings() const;
    double bodyLength() const;

    QPointer<Document> m_document;
    int m_chainStart;
    std::vector<int> m_chain;
    QLabel *m_chainLabel;
    QComboBox *m_style;
    QComboBox *m_dof;
    QRadioButton *m_byPeriod;
    QRadioButton *m_bySpeed;
    QDoubleSpinBox *m_period;
    QDoubleSpinBox *m_speed;
    QDoubleSpinBox *m_strouhal;
    QLabel *m_derived;
    QDoubleSpinBox *m_amplitude;
    QDoubleSpinBox *m_wavelength;
    QSpinBox *m_keys;
    QDoubleSpinBox *m_start;
    QLabel *m_message;
    QPushButton *m_ok;
};

} // namespace nereid
