// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/decimal_spin_box.h"

namespace crawlerlab::gui {

DecimalSpinBox::DecimalSpinBox(QWidget* parent) : QDoubleSpinBox(parent) {
    setGroupSeparatorShown(false);
}

QString DecimalSpinBox::withLocaleDecimalMark(QString text) const {
    const QString mark = locale().decimalPoint();
    const QString other = mark == QLatin1String(",") ? QStringLiteral(".") : QStringLiteral(",");
    return text.replace(other, mark);
}

QValidator::State DecimalSpinBox::validate(QString& text, int& position) const {
    text = withLocaleDecimalMark(text);
    return QDoubleSpinBox::validate(text, position);
}

double DecimalSpinBox::valueFromText(const QString& text) const {
    return QDoubleSpinBox::valueFromText(withLocaleDecimalMark(text));
}

}  // namespace crawlerlab::gui
