// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/table_source_note.h"

#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace crawlerlab::gui {

TableSourceNote::TableSourceNote(QWidget* parent) : QFrame(parent) {
    setObjectName(QStringLiteral("tableSourceNote"));
    setFrameShape(QFrame::StyledPanel);
    // The value table's banner colour: the note and the banner tell the same thing.
    setAutoFillBackground(true);
    QPalette colours = palette();
    colours.setColor(QPalette::Window, QColor(255, 236, 179));
    colours.setColor(QPalette::WindowText, Qt::black);
    setPalette(colours);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 4, 6, 4);
    text_ = new QLabel(this);
    text_->setWordWrap(true);
    back_ = new QPushButton(tr("Show the run's tables"), this);
    back_->setToolTip(tr("The value table shows what the algorithm below learns again"));
    layout->addWidget(text_);
    layout->addWidget(back_, 0, Qt::AlignLeft);
    connect(back_, &QPushButton::clicked, this, &TableSourceNote::backRequested);
    hide();
}

void TableSourceNote::setSource(const QString& source) {
    if (source.isEmpty()) {
        text_->clear();
        hide();
        return;
    }
    text_->setText(tr("The value table shows %1, not the run set up below.").arg(source));
    show();
}

QString TableSourceNote::text() const {
    return text_->text();
}

}  // namespace crawlerlab::gui
