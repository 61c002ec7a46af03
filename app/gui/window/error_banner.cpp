// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/window/error_banner.h"

#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

namespace crawlerlab::gui {

ErrorBanner::ErrorBanner(QWidget* parent) : QFrame(parent), text_(new QLabel(this)), details_(new QLabel(this)) {
    setObjectName(QStringLiteral("errorBanner"));
    details_->setObjectName(QStringLiteral("errorDetails"));
    setStyleSheet(
        QStringLiteral("#errorBanner { background: #fde2e1; border: 1px solid #b2182b; }"
                       "#errorBanner QLabel { color: #7a0c1a; font-weight: bold; }"
                       "#errorBanner QLabel#errorDetails { font-weight: normal; }"));
    text_->setWordWrap(true);
    text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    // A traceback keeps its lines and indentation: plain text, fixed width, selectable for copying. A long line
    // wraps rather than being cut, since its end is the line number ("...agent.py", line 17, in learn").
    details_->setTextFormat(Qt::PlainText);
    details_->setWordWrap(true);
    details_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    details_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    details_->hide();
    auto* close = new QToolButton(this);
    close->setText(tr("Dismiss"));
    close->setToolTip(tr("Hide this message"));
    connect(close, &QToolButton::clicked, this, &ErrorBanner::dismiss);
    auto* texts = new QVBoxLayout;
    texts->addWidget(text_);
    texts->addWidget(details_);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 4, 4, 4);
    layout->addLayout(texts, 1);
    layout->addWidget(close, 0, Qt::AlignTop);
    hide();
}

void ErrorBanner::showError(const QString& message) {
    const qsizetype lineEnd = message.indexOf(QLatin1Char('\n'));
    text_->setText(lineEnd < 0 ? message : message.left(lineEnd));
    details_->setText(lineEnd < 0 ? QString() : message.mid(lineEnd + 1));
    details_->setVisible(lineEnd >= 0);
    show();
}

void ErrorBanner::dismiss() {
    text_->clear();
    details_->clear();
    details_->hide();
    hide();
}

QString ErrorBanner::message() const {
    if (isHidden()) return QString();
    return details_->text().isEmpty() ? text_->text() : text_->text() + QLatin1Char('\n') + details_->text();
}

QString ErrorBanner::details() const {
    return isHidden() ? QString() : details_->text();
}

}  // namespace crawlerlab::gui
