// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/window/error_banner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>

namespace crawlerlab::gui {

ErrorBanner::ErrorBanner(QWidget* parent) : QFrame(parent), text_(new QLabel(this)) {
    setObjectName(QStringLiteral("errorBanner"));
    setStyleSheet(
        QStringLiteral("#errorBanner { background: #fde2e1; border: 1px solid #b2182b; }"
                       "#errorBanner QLabel { color: #7a0c1a; font-weight: bold; }"));
    text_->setWordWrap(true);
    text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* close = new QToolButton(this);
    close->setText(tr("Dismiss"));
    close->setToolTip(tr("Hide this message"));
    connect(close, &QToolButton::clicked, this, &ErrorBanner::dismiss);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 4, 4, 4);
    layout->addWidget(text_, 1);
    layout->addWidget(close);
    hide();
}

void ErrorBanner::showError(const QString& message) {
    text_->setText(message);
    show();
}

void ErrorBanner::dismiss() {
    text_->clear();
    hide();
}

QString ErrorBanner::message() const {
    return isHidden() ? QString() : text_->text();
}

}  // namespace crawlerlab::gui
