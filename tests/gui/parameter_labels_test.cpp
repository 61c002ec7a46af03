// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Each row of the setup panel's algorithm form names its own parameter, in English and German: no label is
// another row's (the neural V-function's activation once read "Hidden units", the row above's).
#include <QLabel>
#include <QSet>
#include <string>

#include "app/gui/run/parameter_editor.h"
#include "app/gui/run/setup_panel.h"
#include "gui_test_support.h"
#include "lesson_driver.h"
#include "sdk/translation.h"

namespace crawlerlab::gui::testing {
namespace {

class ParameterLabels : public GuiTest, public ::testing::WithParamInterface<const char*> {
protected:
    void SetUp() override {
        ASSERT_EQ(installTranslations(QString::fromLatin1(GetParam())), QString::fromLatin1(GetParam()));
        GuiTest::SetUp();
    }
    void TearDown() override {
        GuiTest::TearDown();
        removeTranslations();
    }
    /** The labels of the agent form's rows, by the key of the parameter each row edits. */
    QHash<QString, QString> rowLabels() const {
        QHash<QString, QString> labels;
        for (const QLabel* label : window->setupPanel()->agentEditor()->findChildren<QLabel*>())
            if (label->buddy()) labels.insert(label->buddy()->objectName(), label->text());
        return labels;
    }
};

TEST_P(ParameterLabels, EveryAlgorithmsRowsHaveLabelsOfTheirOwn) {
    SetupPanel& setup = *window->setupPanel();
    int algorithms = 0;
    for (const QString& id : session->registry().agentIds()) {
        // A script algorithm first asks for its file: its rows are the script's own.
        if (session->registry().scriptAgentPlugin(id)) continue;
        choose(setup.algorithmBox(), id);
        ASSERT_EQ(session->choice().agentId, id);
        ++algorithms;
        const QHash<QString, QString> labels = rowLabels();
        ASSERT_FALSE(labels.isEmpty()) << id.toStdString();
        QHash<QString, QString> keyOf;
        for (auto it = labels.begin(); it != labels.end(); ++it) {
            EXPECT_FALSE(keyOf.contains(it.value()))
                << id.toStdString() << ": \"" << it.value().toStdString() << "\" labels both " << it.key().toStdString()
                << " and " << keyOf.value(it.value()).toStdString();
            keyOf.insert(it.value(), it.key());
        }
    }
    EXPECT_GE(algorithms, 3);
    choose(setup.algorithmBox(), QStringLiteral("nnapprox"));
    EXPECT_EQ(rowLabels().value(QStringLiteral("activation")),
              QString::fromUtf8(std::string(GetParam()) == "de" ? "Aktivierungsfunktion" : "Activation"));
}

INSTANTIATE_TEST_SUITE_P(Languages, ParameterLabels, ::testing::Values("en", "de"));

}  // namespace
}  // namespace crawlerlab::gui::testing
