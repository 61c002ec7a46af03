// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/script_chooser.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace crawlerlab::gui {

ScriptChooser::ScriptChooser(QWidget* parent) : QWidget(parent) {
    name_ = new QLineEdit(this);
    name_->setObjectName(QStringLiteral("scriptFile"));
    name_->setReadOnly(true);
    name_->setPlaceholderText(tr("no file chosen"));
    // Room for a name like "q_learning_agent.py", so that the panel does not cut it to its last letters.
    name_->setMinimumWidth(name_->fontMetrics().horizontalAdvance(QStringLiteral("q_learning_agent.py")) + 12);
    choose_ = new QPushButton(tr("Choose…"), this);
    choose_->setObjectName(QStringLiteral("chooseScript"));
    choose_->setToolTip(tr("The .py file whose class Agent learns (docs/python.md)"));
    reload_ = new QPushButton(tr("Reload"), this);
    reload_->setObjectName(QStringLiteral("reloadScript"));
    reload_->setToolTip(tr("Read the file again after editing it; learning starts over"));
    // The name above its buttons: side by side they made the setup panel the window's widest column, and with a
    // German "Wählen…" and "Neu laden" the window no longer fit a 1024x768 projector.
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(choose_);
    buttons->addWidget(reload_);
    buttons->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(name_);
    layout->addLayout(buttons);
    connect(choose_, &QPushButton::clicked, this, &ScriptChooser::choose);
    connect(reload_, &QPushButton::clicked, this, &ScriptChooser::reloadRequested);
    setFile(QString());
}

void ScriptChooser::setFile(const QString& file) {
    file_ = file;
    name_->setText(QFileInfo(file).fileName());
    name_->setToolTip(file);
    reload_->setEnabled(!file.isEmpty());
}

void ScriptChooser::choose() {
    const QString file = askForFile(this, file_);
    if (!file.isEmpty()) emit fileChosen(file);
}

QString ScriptChooser::askForFile(QWidget* parent, const QString& current) {
    const QString folder = current.isEmpty() ? QString() : QFileInfo(current).absolutePath();
    return QFileDialog::getOpenFileName(parent, tr("Choose a Python agent"), folder,
                                        tr("Python agents (*.py);;All files (*)"));
}

}  // namespace crawlerlab::gui
