// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The Help menu: the user guide (F1), the keyboard shortcuts of every action, and About with the versions of
// CrawlerLab, Qt and the connected robot's firmware.
#include <QAction>
#include <QApplication>
#include <QDesktopServices>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QTableWidget>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextDocument>
#include <QUrl>
#include <QVBoxLayout>

#include "app/gui/robot/robot_panel.h"
#include "app/gui/window/main_window.h"

namespace crawlerlab::gui {

namespace {
// The guide as installed (GNUInstallDirs' docdir beside bindir), else the repository's this program was built from.
QString userGuidePath() {
    QStringList candidates;
#ifdef CRAWLERLAB_BINDIR_TO_DOCDIR
    candidates << QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral(CRAWLERLAB_BINDIR_TO_DOCDIR));
#endif
#ifdef CRAWLERLAB_SOURCE_DOCDIR
    candidates << QStringLiteral(CRAWLERLAB_SOURCE_DOCDIR);
#endif
    for (const QString& folder : candidates) {
        const QFileInfo guide(QDir(folder).filePath(QStringLiteral("user-guide.md")));
        if (guide.isReadable()) return guide.absoluteFilePath();
    }
    return {};
}
// The guide's screenshots (a whole window, 1024 pixels wide) at most `width` wide, so the viewer reads without
// scrolling sideways; a picture keeps its proportions.
void fitImagesTo(QTextDocument* document, int width) {
    for (QTextBlock block = document->begin(); block.isValid(); block = block.next()) {
        for (auto it = block.begin(); !it.atEnd(); ++it) {
            const QTextFragment fragment = it.fragment();
            QTextImageFormat image = fragment.charFormat().toImageFormat();
            if (!image.isValid()) continue;
            const QImage picture = document->resource(QTextDocument::ImageResource, QUrl(image.name())).value<QImage>();
            if (picture.isNull() || picture.width() <= width) continue;
            image.setWidth(width);
            image.setHeight(picture.height() * static_cast<double>(width) / picture.width());
            QTextCursor cursor(document);
            cursor.setPosition(fragment.position());
            cursor.setPosition(fragment.position() + fragment.length(), QTextCursor::KeepAnchor);
            cursor.setCharFormat(image);
        }
    }
}
}  // namespace

void MainWindow::buildHelpMenu() {
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* guide = help->addAction(tr("&User guide"));
    guide->setObjectName(QStringLiteral("userGuideAction"));
    guide->setShortcut(QKeySequence::HelpContents);
    addAction(guide);
    connect(guide, &QAction::triggered, this, &MainWindow::showUserGuide);
    QAction* keys = help->addAction(tr("&Keyboard shortcuts"));
    keys->setObjectName(QStringLiteral("shortcutsAction"));
    connect(keys, &QAction::triggered, this, &MainWindow::showShortcuts);
    help->addSeparator();
    QAction* about = help->addAction(tr("&About CrawlerLab"));
    about->setObjectName(QStringLiteral("aboutAction"));
    about->setMenuRole(QAction::AboutRole);
    connect(about, &QAction::triggered, this, [this] {
        QMessageBox box(QMessageBox::Information, tr("About CrawlerLab"), aboutText(), QMessageBox::Close, this);
        box.setObjectName(QStringLiteral("aboutBox"));
        box.setTextFormat(Qt::PlainText);
        box.exec();
    });
}

QString MainWindow::aboutText() const {
    const QString firmware = robotPanel_->firmwareVersion();
    return tr("CrawlerLab %1\nA reinforcement-learning lab around the Crawler robot (Tokic, Fessler and Ertel).\n\n"
              "Qt %2 (built with %3)\n%4")
        .arg(QCoreApplication::applicationVersion(), QString::fromLatin1(qVersion()), QStringLiteral(QT_VERSION_STR),
             firmware.isEmpty() ? tr("Robot: none connected")
                                : tr("Robot firmware %1 at %2").arg(firmware, robotPanel_->currentPort()));
}

void MainWindow::showUserGuide() {
    const QString path = userGuidePath();
    if (path.isEmpty()) {
        showError(tr("The user guide (user-guide.md) is neither installed nor in the source tree"));
        return;
    }
    if (QDesktopServices::openUrl(QUrl::fromLocalFile(path))) {
        showStatus(tr("The user guide: %1").arg(path));
        return;
    }
    showGuideHere(path);
}

void MainWindow::showGuideHere(const QString& path) {
    // No program opens Markdown files here (a classroom PC without xdg-open): the guide in a window of our own,
    // its pictures and links followed, and its path to copy for another reader.
    QDialog dialog(this);
    dialog.setObjectName(QStringLiteral("userGuideViewer"));
    dialog.setWindowTitle(tr("User guide"));
    auto* where = new QLabel(tr("No program to open Markdown files was found; the guide is %1").arg(path), &dialog);
    where->setObjectName(QStringLiteral("userGuidePath"));
    where->setWordWrap(true);
    where->setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
    auto* browser = new QTextBrowser(&dialog);
    browser->setObjectName(QStringLiteral("userGuideText"));
    browser->setOpenExternalLinks(true);
    browser->setSource(QUrl::fromLocalFile(path), QTextDocument::MarkdownResource);
    fitImagesTo(browser->document(), 700);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    auto* layout = new QVBoxLayout(&dialog);
    layout->addWidget(where);
    layout->addWidget(browser, 1);
    layout->addWidget(buttons);
    // Within a projector's 1024x768, beside the window it belongs to.
    dialog.resize(760, 620);
    showStatus(tr("The user guide: %1").arg(path));
    dialog.exec();
}

namespace {
// A standard key sequence also lists the platform's aliases (Undo is Ctrl+Z and F14 on X11, for the Sun keyboard's
// Undo key): only the keys of an ordinary keyboard are shown, the ones a student can press.
bool isOnAKeyboard(const QKeySequence& sequence) {
    for (int i = 0; i < sequence.count(); ++i) {
        const Qt::Key key = sequence[i].key();
        if ((key >= Qt::Key_F13 && key <= Qt::Key_F35) || key >= Qt::Key_Back) return false;
    }
    return !sequence.isEmpty();
}
}  // namespace

void MainWindow::showShortcuts() {
    QDialog dialog(this);
    dialog.setObjectName(QStringLiteral("shortcutsDialog"));
    dialog.setWindowTitle(tr("Keyboard shortcuts"));
    auto* table = new QTableWidget(&dialog);
    table->setColumnCount(2);
    table->setHorizontalHeaderLabels({tr("Action"), tr("Keys")});
    table->verticalHeader()->hide();
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    // Every action of the window that has keys, once, in the order of the menus.
    QList<QAction*> seen;
    for (QAction* menu : menuBar()->actions()) {
        if (!menu->menu()) continue;
        for (QAction* action : menu->menu()->actions()) {
            if (action->shortcuts().isEmpty() || seen.contains(action)) continue;
            seen.append(action);
            QStringList keys;
            for (const QKeySequence& key : action->shortcuts())
                if (isOnAKeyboard(key)) keys << key.toString(QKeySequence::NativeText);
            if (keys.isEmpty()) continue;
            const int row = table->rowCount();
            table->insertRow(row);
            table->setItem(row, 0, new QTableWidgetItem(action->text().remove(QLatin1Char('&'))));
            table->setItem(row, 1, new QTableWidgetItem(keys.join(QStringLiteral(", "))));
        }
    }
    // The names whole, however long a language makes them; the keys take the rest.
    table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    table->setWordWrap(false);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    auto* layout = new QVBoxLayout(&dialog);
    layout->addWidget(table);
    layout->addWidget(buttons);
    dialog.resize(460, 520);
    dialog.exec();
}

}  // namespace crawlerlab::gui
