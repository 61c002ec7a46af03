// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A parameter's number box as a class types into it: the language's decimal mark ("0,95" in German) and the
// other one ("0.95", as in the papers and the world files) both mean the decimal point, never a digit to drop.
#include <QDoubleSpinBox>

namespace crawlerlab::gui {

class DecimalSpinBox : public QDoubleSpinBox {
    Q_OBJECT

public:
    explicit DecimalSpinBox(QWidget* parent = nullptr);

    QValidator::State validate(QString& text, int& position) const override;
    double valueFromText(const QString& text) const override;

private:
    /** `text` with the other decimal mark replaced by the locale's (no thousands separators are shown). */
    QString withLocaleDecimalMark(QString text) const;
};

}  // namespace crawlerlab::gui
