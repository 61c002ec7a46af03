// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/window/error_banner.h"

#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QToolButton>
#include <QVBoxLayout>

namespace crawlerlab::gui {

namespace {
// The most lines of text the banner takes from the value table before it scrolls, and the fewest it keeps when the
// window is small. Its height is its text's at its width, within those, so that neither a long message nor a long
// traceback raises the window's minimum size (on a 1024x768 projector the window would grow off the screen).
constexpr int kMostLines = 8;
constexpr int kFewestLines = 2;

// A scroll area as tall as its text at its width (up to kMostLines), and no wider at the least than a scroll bar:
// the text wraps at the window's width, and what still does not fit (a path without spaces, many lines) scrolls.
class MessageScrollArea : public QScrollArea {
public:
    explicit MessageScrollArea(QWidget* parent) : QScrollArea(parent) {
        setFrameShape(QFrame::NoFrame);
        setWidgetResizable(true);
        setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
        setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
        setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
        viewport()->setAutoFillBackground(false);
    }
    QSize minimumSizeHint() const override {
        return QSize(verticalScrollBar()->sizeHint().width() * 2, qMin(lines(kFewestLines), sizeHint().height()));
    }
    QSize sizeHint() const override {
        if (!widget()) return QScrollArea::sizeHint();
        const int width = qMax(viewport()->width(), 1);
        const int needed =
            widget()->hasHeightForWidth() ? widget()->heightForWidth(width) : widget()->sizeHint().height();
        const int scrollBar =
            widget()->minimumSizeHint().width() > width ? horizontalScrollBar()->sizeHint().height() : 0;
        // Cut between two lines, never through one: the scroll bar says there is more.
        const int most = fontMetrics().lineSpacing() * kMostLines + scrollBar;
        return QSize(width, needed + scrollBar > lines(kMostLines) ? most : needed + scrollBar);
    }

protected:
    void resizeEvent(QResizeEvent* event) override {
        const int before = sizeHint().height();
        QScrollArea::resizeEvent(event);
        // A new width wraps the text anew: the layout asks for the new height.
        if (sizeHint().height() != before) updateGeometry();
    }

private:
    int lines(int count) const { return fontMetrics().lineSpacing() * count + 4; }
};
}  // namespace

ErrorBanner::ErrorBanner(QWidget* parent) : QFrame(parent), text_(new QLabel), details_(new QLabel) {
    setObjectName(QStringLiteral("errorBanner"));
    details_->setObjectName(QStringLiteral("errorDetails"));
    setStyleSheet(
        QStringLiteral("#errorBanner { background: #fde2e1; border: 1px solid #b2182b; }"
                       "#errorBanner QLabel { color: #7a0c1a; font-weight: bold; }"
                       "#errorBanner QLabel#errorDetails { font-weight: normal; }"
                       "#errorBanner QScrollArea, #errorBanner QWidget#errorTexts { background: transparent; }"));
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
    auto* texts = new QWidget;
    texts->setObjectName(QStringLiteral("errorTexts"));
    auto* textsLayout = new QVBoxLayout(texts);
    textsLayout->setContentsMargins(0, 0, 0, 0);
    textsLayout->addWidget(text_);
    textsLayout->addWidget(details_);
    scroll_ = new MessageScrollArea(this);
    scroll_->setWidget(texts);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 4, 4, 4);
    layout->addWidget(scroll_, 1);
    layout->addWidget(close, 0, Qt::AlignTop);
    hide();
}

void ErrorBanner::showError(const QString& message) {
    const qsizetype lineEnd = message.indexOf(QLatin1Char('\n'));
    text_->setText(lineEnd < 0 ? message : message.left(lineEnd));
    details_->setText(lineEnd < 0 ? QString() : message.mid(lineEnd + 1));
    details_->setVisible(lineEnd >= 0);
    // All of it, also when the banner shows only its start.
    text_->setToolTip(message.left(2000));
    const bool wasHidden = isHidden();
    show();
    scroll_->updateGeometry();
    if (wasHidden) emit shownChanged(true);
}

void ErrorBanner::dismiss() {
    text_->clear();
    details_->clear();
    details_->hide();
    if (isHidden()) return;
    hide();
    emit shownChanged(false);
}

QString ErrorBanner::message() const {
    if (isHidden()) return QString();
    return details_->text().isEmpty() ? text_->text() : text_->text() + QLatin1Char('\n') + details_->text();
}

QString ErrorBanner::details() const {
    return isHidden() ? QString() : details_->text();
}

}  // namespace crawlerlab::gui
