// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// World files from the editor: save, reopen, compare; the `*` in the title;
// the unsaved-changes question (Save, Discard, Cancel) before edits are lost.
#include "app/gui/world/world_files.h"

#include <QAbstractButton>
#include <QFile>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QTimer>

#include "app/gui/window/error_banner.h"
#include "app/gui/world/world_document.h"
#include "gui_test_support.h"
#include "sdk/world_file.h"

namespace crawlerlab::gui::testing {

namespace {
// Answers the next modal question with `button` once it is up; records whether one appeared.
void answerPrompt(QMessageBox::StandardButton button, bool* appeared) {
    QTimer::singleShot(50, [button, appeared] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        *appeared = box && box->objectName() == "unsavedChangesPrompt";
        if (box) box->button(button)->click();
    });
}
}  // namespace

TEST_F(GuiTest, SaveReopenCompare) {
    QTemporaryDir dir;
    const QString path = dir.filePath("edited.world.json");
    window->worldDocument()->setReward(2, 3, core::Down, -4.25);
    window->worldDocument()->setSlip(0.1);
    const World edited = window->worldDocument()->world();
    EXPECT_TRUE(window->windowTitle().contains("[*]"));
    EXPECT_TRUE(window->isWindowModified());
    ASSERT_TRUE(window->worldFiles()->saveTo(path)) << window->errorBanner()->message().toStdString();
    EXPECT_FALSE(window->isWindowModified());
    EXPECT_EQ(window->worldDocument()->path(), path);

    QString error;
    const std::optional<World> saved = loadWorld(path, &error);
    ASSERT_TRUE(saved) << error.toStdString();
    EXPECT_EQ(*saved, edited);

    ASSERT_TRUE(window->openWorld("preset:cliff"));
    ASSERT_TRUE(window->openWorld(path));
    EXPECT_EQ(window->worldDocument()->world(), edited);
    EXPECT_EQ(*session->model(), edited);
    EXPECT_FALSE(window->isWindowModified());
}

TEST_F(GuiTest, AMalformedWorldFileLeavesTheEditsAlone) {
    window->worldDocument()->setReward(0, 1, core::Left, 9);
    QTemporaryDir dir;
    const QString path = dir.filePath("broken.world.json");
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("{ not json");
    file.close();
    bool appeared = false;
    answerPrompt(QMessageBox::Discard, &appeared);
    EXPECT_FALSE(window->openWorld(path));
    EXPECT_TRUE(appeared);
    EXPECT_FALSE(window->errorBanner()->message().isEmpty());
    EXPECT_FLOAT_EQ(session->model()->reward(0, 1, core::Left), 9.0f);  // the run keeps the edited world
    EXPECT_FLOAT_EQ(window->worldDocument()->world().reward(0, 1, core::Left), 9.0f);
}

TEST_F(GuiTest, CancelInTheUnsavedChangesPromptKeepsTheEdits) {
    window->worldDocument()->setReward(1, 1, core::Up, 5);
    bool appeared = false;
    answerPrompt(QMessageBox::Cancel, &appeared);
    EXPECT_FALSE(window->openWorld("preset:cliff"));
    EXPECT_TRUE(appeared);
    EXPECT_EQ(session->rows(), 5);
    EXPECT_TRUE(window->isWindowModified());
    EXPECT_FLOAT_EQ(window->worldDocument()->world().reward(1, 1, core::Up), 5.0f);
}

TEST_F(GuiTest, DiscardInTheUnsavedChangesPromptLoadsTheOtherWorld) {
    window->worldDocument()->setReward(1, 1, core::Up, 5);
    bool appeared = false;
    answerPrompt(QMessageBox::Discard, &appeared);
    EXPECT_TRUE(window->openWorld("preset:cliff"));
    EXPECT_TRUE(appeared);
    EXPECT_FALSE(window->isWindowModified());
    EXPECT_EQ(window->worldDocument()->world().rows, session->rows());
}

TEST_F(GuiTest, SaveInThePromptOnClosingSavesTheWorldFile) {
    QTemporaryDir dir;
    const QString path = dir.filePath("kept.world.json");
    window->worldDocument()->setReward(0, 0, core::Right, 2);
    ASSERT_TRUE(window->worldFiles()->saveTo(path));
    window->worldDocument()->setReward(0, 0, core::Right, 3);
    bool appeared = false;
    answerPrompt(QMessageBox::Save, &appeared);
    EXPECT_TRUE(window->close());
    EXPECT_TRUE(appeared);
    const std::optional<World> saved = loadWorld(path, nullptr);
    ASSERT_TRUE(saved);
    EXPECT_FLOAT_EQ(saved->reward(0, 0, core::Right), 3.0f);
}

TEST_F(GuiTest, ClosingWithoutEditsAsksNothing) {
    EXPECT_TRUE(window->close());
}

}  // namespace crawlerlab::gui::testing
