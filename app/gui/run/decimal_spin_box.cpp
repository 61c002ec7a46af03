// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/decimal_spin_box.h"

#include <QLineEdit>
#include <QMetaObject>
#include <QRegularExpression>
#include <cmath>

namespace crawlerlab::gui {

DecimalSpinBox::DecimalSpinBox(QWidget* parent) : QDoubleSpinBox(parent) {
    setGroupSeparatorShown(false);
    // The value is what was typed once Enter is pressed or the box is left, never each keystroke on the way:
    // "1e-3" passed through ε = 1, and a text refused at Enter brought that back instead of the value before.
    setKeyboardTracking(false);
}

QString DecimalSpinBox::withLocaleDecimalMark(QString text) const {
    const QString mark = locale().decimalPoint();
    const QString other = mark == QLatin1String(",") ? QStringLiteral(".") : QStringLiteral(",");
    return text.replace(other, mark);
}

namespace {
bool hasExponent(const QString& text) {
    return text.contains(QLatin1Char('e'), Qt::CaseInsensitive);
}
}  // namespace

QValidator::State DecimalSpinBox::validateScientific(const QString& text) const {
    const QString mark = QRegularExpression::escape(locale().decimalPoint());
    // A mantissa, an "e", an exponent; the exponent may still be on its way ("1e", "1e-").
    static const QString kPattern = QStringLiteral("^[+-]?(\\d+(%1\\d*)?|%1\\d+)[eE]([+-]?)(\\d*)$");
    const QRegularExpressionMatch parts = QRegularExpression(kPattern.arg(mark)).match(text.trimmed());
    if (!parts.hasMatch()) return QValidator::Invalid;
    if (parts.captured(4).isEmpty()) return QValidator::Intermediate;
    bool ok = false;
    const double value = locale().toDouble(text.trimmed(), &ok);
    if (!ok || !std::isfinite(value) || value < minimum() || value > maximum()) return QValidator::Intermediate;
    // Held as it says, not rounded to the box's decimals (1e-7 in a box of three would be 0).
    const double scale = std::pow(10.0, decimals());
    if (std::fabs(std::round(value * scale) / scale - value) > 1e-9 * std::fmax(1.0, std::fabs(value)))
        return QValidator::Intermediate;
    return QValidator::Acceptable;
}

QValidator::State DecimalSpinBox::validate(QString& text, int& position) const {
    text = withLocaleDecimalMark(text);
    if (hasExponent(text)) return validateScientific(text);
    const QValidator::State plain = QDoubleSpinBox::validate(text, position);
    // "2,5" in a box of [0, 1] may be the start of "2,5e-1": on its way, not wrong (Enter alone brings the value
    // before back).
    const QString mark = QRegularExpression::escape(locale().decimalPoint());
    const QRegularExpression mantissa(QStringLiteral("^[+-]?(\\d+(%1\\d*)?|%1\\d+)$").arg(mark));
    if (plain == QValidator::Invalid && mantissa.match(text.trimmed()).hasMatch()) return QValidator::Intermediate;
    if (plain == QValidator::Invalid) announceRefused(text);
    return plain;
}

void DecimalSpinBox::fixup(QString& input) const {
    // Enter, or leaving the box, on a text that is no value of the box (out of range): the value before stays.
    announceRefused(input);
    QDoubleSpinBox::fixup(input);
}

void DecimalSpinBox::announceRefused(const QString& text) const {
    // Only what the user typed: the box also validates its own texts (a value set, the arrows).
    if (!hasFocus() || text.trimmed().isEmpty()) return;
    auto* self = const_cast<DecimalSpinBox*>(this);
    QMetaObject::invokeMethod(
        self, [self, text] { emit self->refused(text); }, Qt::QueuedConnection);
}

double DecimalSpinBox::valueFromText(const QString& text) const {
    const QString decimal = withLocaleDecimalMark(text);
    if (hasExponent(decimal)) return locale().toDouble(decimal.trimmed());
    return QDoubleSpinBox::valueFromText(decimal);
}

}  // namespace crawlerlab::gui
