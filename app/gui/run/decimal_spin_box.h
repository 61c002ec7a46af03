// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A parameter's number box as a class types into it: the language's decimal mark ("0,95" in German) and the
// other one ("0.95", as in the papers and the world files) both mean the decimal point, never a digit to drop.
// Scientific notation ("1e-3", "2,5E2") is the number it says: taken when the box can hold it (in range, within
// its decimals), else refused, so that Enter brings the previous value back. (QDoubleSpinBox drops the "e" and
// what follows, and "1e-3" became ε = 1.) A refused text (a letter, a sign the range has not, a number out of
// range at Enter) is announced by refused(), so that the form can say why the value stayed.
#include <QDoubleSpinBox>

namespace crawlerlab::gui {

class DecimalSpinBox : public QDoubleSpinBox {
    Q_OBJECT

public:
    explicit DecimalSpinBox(QWidget* parent = nullptr);

    QValidator::State validate(QString& text, int& position) const override;
    double valueFromText(const QString& text) const override;
    void fixup(QString& input) const override;

signals:
    /** `text` was typed but not taken: not a number, or out of the box's range. Queued from the validation. */
    void refused(const QString& text);

private:
    /** Emits refused(`text`) once the validation is over, when the user is typing here. */
    void announceRefused(const QString& text) const;

    /** The validation of text with an exponent; Invalid when `text` is no number in scientific notation. */
    QValidator::State validateScientific(const QString& text) const;
    /** `text` with the other decimal mark replaced by the locale's (no thousands separators are shown). */
    QString withLocaleDecimalMark(QString text) const;
};

}  // namespace crawlerlab::gui
