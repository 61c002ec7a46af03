// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/parameter_editor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPalette>
#include <QSpinBox>
#include <cmath>
#include <limits>

#include "app/gui/run/decimal_spin_box.h"

namespace crawlerlab::gui {

namespace {
// The error banner's pale red: a box whose typed text was refused.
const QColor kRefusedBackground(0xfd, 0xe2, 0xe1);
// Enough decimals for γ = 0.95 or ε = 0.05, and for α = 0.005 in a small-step experiment.
const int kDecimals = 3;

double boundOr(const QVariant& bound, double otherwise) {
    return bound.isValid() ? bound.toDouble() : otherwise;
}
}  // namespace

ParameterEditor::ParameterEditor(QWidget* parent) : QWidget(parent), form_(new QFormLayout(this)) {
    form_->setContentsMargins(0, 0, 0, 0);
    form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    // A field goes under its label when both do not fit side by side (a long label in German, a narrow panel).
    form_->setRowWrapPolicy(QFormLayout::WrapLongRows);
}

void ParameterEditor::setDescriptions(const ParameterDescriptions& descriptions, const ParameterSet& values,
                                      const QStringList& hiddenKeys) {
    // Later, not now: the editor whose change rebuilds the form (a choice that restarts learning) is still
    // in its signal, and deleting it there is a use after free.
    while (form_->rowCount() > 0) {
        const QFormLayout::TakeRowResult row = form_->takeRow(0);
        for (QLayoutItem* item : {row.labelItem, row.fieldItem}) {
            if (!item) continue;
            if (QWidget* widget = item->widget()) {
                widget->hide();
                widget->deleteLater();
            }
            delete item;
        }
    }
    editors_.clear();
    descriptions_ = descriptions;
    values_ = defaultParameters(descriptions);
    for (auto it = values.begin(); it != values.end(); ++it) values_[it.key()] = it.value();
    for (const ParameterDescription& description : descriptions) {
        if (hiddenKeys.contains(description.key)) continue;
        QWidget* editor = createEditor(description, values_.value(description.key));
        editor->setToolTip(description.help);
        editor->setObjectName(description.key);
        auto* label = new QLabel(description.label, this);
        label->setToolTip(description.help);
        label->setBuddy(editor);
        form_->addRow(label, editor);
        editors_.insert(description.key, editor);
    }
    showUsedRows();
}

void ParameterEditor::showUsedRows() {
    for (const ParameterDescription& description : descriptions_)
        if (QWidget* editor = editors_.value(description.key))
            form_->setRowVisible(editor, description.isUsedWith(values_));
}

QWidget* ParameterEditor::createEditor(const ParameterDescription& d, const QVariant& value) {
    const QString key = d.key;
    switch (d.type) {
    case ParameterType::Real: {
        auto* box = new DecimalSpinBox(this);
        // Small defaults (a threshold θ of 1e-4) need more digits than γ or ε to be seen at all.
        const double magnitude = std::fabs(d.defaultValue.toDouble());
        box->setDecimals(magnitude > 0 && magnitude < 0.01 ? 6 : kDecimals);
        box->setRange(boundOr(d.minimum, -1e9), boundOr(d.maximum, 1e9));
        // A hundredth of a [0, 1] range per arrow press: γ from 0.90 to 0.95 in five presses.
        const double span = box->maximum() - box->minimum();
        box->setSingleStep(span <= 1.0 ? 0.01 : std::pow(10.0, std::floor(std::log10(span)) - 2));
        box->setValue(value.toDouble());
        connect(box, &QDoubleSpinBox::valueChanged, this, [this, key](double v) { store(key, v); });
        // A refused text was dropped without a word (α −5, γ 1.5, ε abc): the box turns red, and the range is named.
        // The palette, not a style sheet, which would draw the box without its arrows.
        const QString label = d.label;
        connect(box, &DecimalSpinBox::refused, this, [this, box, label](const QString& text) {
            QPalette refusedColours = box->palette();
            refusedColours.setColor(QPalette::Base, kRefusedBackground);
            box->setPalette(refusedColours);
            emit inputRefused(tr("%1 takes numbers from %L2 to %L3: “%4” is not one, so it stays %L5")
                                  .arg(label)
                                  .arg(box->minimum())
                                  .arg(box->maximum())
                                  .arg(text.trimmed())
                                  .arg(box->value()));
        });
        connect(box->findChild<QLineEdit*>(), &QLineEdit::textEdited, box, [box] { box->setPalette(QPalette()); });
        connect(box, &QDoubleSpinBox::editingFinished, box, [box] {
            if (box->hasAcceptableInput()) box->setPalette(QPalette());
        });
        return box;
    }
    case ParameterType::Integer: {
        auto* box = new QSpinBox(this);
        const int lowest = std::numeric_limits<int>::min(), highest = std::numeric_limits<int>::max();
        box->setRange(static_cast<int>(std::fmax(boundOr(d.minimum, lowest), lowest)),
                      static_cast<int>(std::fmin(boundOr(d.maximum, highest), highest)));
        box->setValue(value.toInt());
        box->setKeyboardTracking(false);  // as DecimalSpinBox: the number typed, not each digit on the way
        connect(box, &QSpinBox::valueChanged, this, [this, key](int v) { store(key, qlonglong(v)); });
        return box;
    }
    case ParameterType::Bool: {
        auto* box = new QCheckBox(this);
        box->setChecked(value.toBool());
        connect(box, &QCheckBox::toggled, this, [this, key](bool v) { store(key, v); });
        return box;
    }
    case ParameterType::Choice: {
        auto* box = new QComboBox(this);
        box->addItems(d.choices);
        box->setCurrentText(value.toString());
        connect(box, &QComboBox::currentTextChanged, this, [this, key](const QString& v) { store(key, v); });
        return box;
    }
    case ParameterType::Text: break;
    }
    auto* line = new QLineEdit(value.toString(), this);
    // Text is applied when the user is done typing, not after every keystroke.
    connect(line, &QLineEdit::editingFinished, this, [this, key, line] { store(key, line->text()); });
    return line;
}

void ParameterEditor::setValue(const QString& key, const QVariant& value) {
    QWidget* editor = editors_.value(key);
    if (auto* box = qobject_cast<QDoubleSpinBox*>(editor)) {
        box->setValue(value.toDouble());
    } else if (auto* box = qobject_cast<QSpinBox*>(editor)) {
        box->setValue(value.toInt());
    } else if (auto* box = qobject_cast<QCheckBox*>(editor)) {
        box->setChecked(value.toBool());
    } else if (auto* box = qobject_cast<QComboBox*>(editor)) {
        box->setCurrentText(value.toString());
    } else if (auto* line = qobject_cast<QLineEdit*>(editor)) {
        line->setText(value.toString());
        store(key, value.toString());
    } else {
        store(key, value);
    }
}

void ParameterEditor::store(const QString& key, const QVariant& value) {
    if (values_.value(key) == value) return;
    values_[key] = value;
    showUsedRows();
    emit valueChanged(key, value);
}

}  // namespace crawlerlab::gui
