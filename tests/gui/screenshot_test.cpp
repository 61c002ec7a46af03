// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The user guide's screenshots are taken the way `crawlerlab --screenshot DIR` takes them.
#include <QImage>
#include <QTemporaryDir>

#include "app/gui/window/screenshot_writer.h"
#include "gui_test_support.h"

namespace crawlerlab::gui::testing {

TEST_F(GuiTest, WritesTheUserGuideScreenshots) {
    QTemporaryDir dir;
    ScreenshotWriter writer(*window);
    QString error;
    ASSERT_TRUE(writer.writeAll(dir.path(), &error)) << error.toStdString();
    ASSERT_EQ(writer.written().size(), 7);
    const QImage main(dir.filePath("main-window.png"));
    EXPECT_EQ(main.size(), QSize(1280, 800));
    for (const char* name : {"value-table-early.png", "value-table.png", "value-table-q.png",
                             "value-table-nnapprox.png", "reward-editor.png", "robot-view.png"}) {
        const QImage image(dir.filePath(name));
        EXPECT_FALSE(image.isNull()) << name;
        EXPECT_GT(image.width(), 400) << name;
    }
}

}  // namespace crawlerlab::gui::testing
