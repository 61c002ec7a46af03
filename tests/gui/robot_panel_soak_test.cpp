// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// A soak of monitor mode as the user has it: the robot panel in the window,
// "Download R and V every refresh" clicked on, connected (a click on Connect)
// to crawlerlab-vcrawler with 1 % of the bytes dropped and 1 % corrupted each
// way. The robot learns on board; every cycle lets it walk for a fifth of a
// second of the wall clock (refreshing), stops it, reads its true tables
// through a clean line (the crawler's SIGUSR1 silences the noise, SIGUSR2
// brings it back), and compares what the panel shows after the next noisy
// download with them. CRAWLERLAB_SOAK_SECONDS sets the simulated time
// (scripts/soak.sh: an hour; the suite: 80 s, longer until a download is checked), CRAWLERLAB_SOAK_SPEED the
// crawler's --speed (scripts/soak.sh: max; the suite: 5). The process's VmRSS
// after the warm-up (a tenth of the run's wall time) and at the end must
// differ by less than 5 %.
#include <gtest/gtest.h>
#include <signal.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QStyle>
#include <QStyleOptionButton>
#include <QTemporaryDir>
#include <QTest>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "app/gui/robot/robot_panel.h"
#include "app/gui/run/run_commands.h"
#include "gui_test_support.h"
#include "tests/support/resident_memory.h"

namespace crawlerlab::gui::testing {
namespace {

using crawlerlab::testing::residentKb;

/** The wall-clock refresh period: at full speed the crawler runs about a hundred times faster than real time. */
const int kRefreshMs = 50;
/** How long the robot walks between two checks, of the wall clock. */
const int kWalkMs = 200;

/** The simulated seconds of scripts/soak.sh (CRAWLERLAB_SOAK_SECONDS); 0 in the suite. */
double soakSeconds() {
    const char* text = std::getenv("CRAWLERLAB_SOAK_SECONDS");
    return text ? std::atof(text) : 0.0;
}

/**
 * The suite's short soak: 80 simulated seconds, and longer (up to 400) until one download has been checked, since
 * a loaded machine gets fewer downloads through in the same simulated time (the timeouts are the wall clock's).
 */
const double kSuiteSeconds = 80.0, kSuiteLongestSeconds = 400.0;

/**
 * The crawler's --speed: CRAWLERLAB_SOAK_SPEED, else five times real time. The link's timeouts are the wall
 * clock's, so a lost frame costs the same wall time at any speed: the faster the crawler, the fewer downloads
 * per simulated minute (docs/testing.md).
 */
QString soakSpeed() {
    const char* text = std::getenv("CRAWLERLAB_SOAK_SPEED");
    return text ? QString::fromLocal8Bit(text) : QStringLiteral("5");
}

/** A click where the user clicks a check box: on its indicator. */
void clickCheckBox(QCheckBox* box) {
    QStyleOptionButton option;
    option.initFrom(box);
    const QRect indicator = box->style()->subElementRect(QStyle::SE_CheckBoxIndicator, &option, box);
    QTest::mouseClick(box, Qt::LeftButton, Qt::NoModifier, indicator.center());
}

class RobotPanelSoak : public GuiTest {
protected:
    void TearDown() override {
        GuiTest::TearDown();
        if (crawler.state() == QProcess::NotRunning) return;
        crawler.kill();
        crawler.waitForFinished(10000);
    }
    QTemporaryDir dir;
    QProcess crawler;
};

}  // namespace

TEST_F(RobotPanelSoak, TheWindowMonitoringUnderNoiseNeverShowsACorruptedTableAndHoldsItsMemory) {
    const bool suite = soakSeconds() == 0.0;
    const double seconds = suite ? kSuiteLongestSeconds : soakSeconds();
    ASSERT_GT(seconds, 0) << "CRAWLERLAB_SOAK_SECONDS must be a positive number of simulated seconds";
    const QString port = dir.filePath(QStringLiteral("crawler0"));
    crawler.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    crawler.start(
        QStringLiteral(CRAWLERLAB_VCRAWLER),
        {QStringLiteral("--pty"), port, QStringLiteral("--speed"), soakSpeed(), QStringLiteral("--drop"),
         QStringLiteral("0.01"), QStringLiteral("--corrupt"), QStringLiteral("0.01"), QStringLiteral("--seed"),
         QStringLiteral("20261218"), QStringLiteral("--seconds"), QString::number(seconds)});
    ASSERT_TRUE(processUntil([&] { return QFileInfo::exists(port); }, 20000));
    const auto crawling = [&] { return crawler.state() == QProcess::Running; };
    const auto signalCrawler = [&](int signal) { ::kill(static_cast<pid_t>(crawler.processId()), signal); };

    window->runCommands()->pause();
    settle();
    RobotPanel* panel = window->robotPanel();
    ASSERT_TRUE(panel);
    window->robotLinkDock()->show();
    window->robotLinkDock()->raise();
    robot::RobotMonitor& monitor = panel->monitor();
    QLineEdit* portEdit = panel->portBox()->lineEdit();
    portEdit->clear();
    QTest::keyClicks(portEdit, port);
    QPushButton* connect = nullptr;
    for (QPushButton* b : panel->findChildren<QPushButton*>())
        if (b->text() == QStringLiteral("Connect")) connect = b;
    ASSERT_TRUE(connect);
    QTest::mouseClick(connect, Qt::LeftButton);
    ASSERT_TRUE(processUntil([&] { return monitor.isConnected(); }, 20000)) << "no Hello answered";
    // Telemetry off: the shown R changes by downloads alone, so that a stopped robot's tables are one truth.
    if (panel->telemetryBox()->isChecked()) clickCheckBox(panel->telemetryBox());
    ASSERT_FALSE(panel->telemetryBox()->isChecked());
    clickCheckBox(panel->autoDownloadBox());
    ASSERT_TRUE(panel->autoDownloadBox()->isChecked());
    panel->setRefreshInterval(kRefreshMs);

    enum class Phase { Walking, Truth, Checking } phase = Phase::Walking;
    long long downloads = 0, checked = 0, wrong = 0, lostLinks = 0, failures = 0, cycles = 0;
    std::vector<int16_t> trueRewards;
    std::vector<double> trueValues;
    QObject::connect(&monitor, &robot::RobotMonitor::connectionChanged, [&](bool up) { lostLinks += !up; });
    QObject::connect(&monitor, &robot::RobotMonitor::commandFailed, [&](const QString& why) {
        ++failures;
        if (std::getenv("CRAWLERLAB_SOAK_VERBOSE")) std::printf("%s\n", qPrintable(why));
    });
    // Connected after the panel's own: the panel has shown the download when this runs.
    QObject::connect(&monitor, &robot::RobotMonitor::tablesDownloaded, [&] {
        ++downloads;
        if (phase == Phase::Truth) {
            trueRewards = monitor.rewards();
            trueValues = monitor.values();
        } else if (phase == Phase::Checking) {
            ++checked;
            const std::vector<core::Value>& shownR = panel->robotWorld().rewards;
            bool same = shownR.size() == trueRewards.size() && panel->robotValues() == trueValues;
            for (size_t i = 0; same && i < shownR.size(); ++i) same = shownR[i] == trueRewards[i];
            wrong += !same;
            EXPECT_TRUE(same) << "the panel shows tables the robot does not have, download " << downloads;
        }
    });

    QElapsedTimer wall;
    wall.start();
    std::vector<std::pair<qint64, long>> memory;  // (wall ms, VmRSS kB) at the end of every cycle
    // The suite's soak ends once its simulated time is over (read from the wall clock at the crawler's speed) and
    // a download has been checked; a soak of scripts/soak.sh when the crawler has run its time.
    const double speed = soakSpeed().toDouble();
    const double suiteWallMs = speed > 0 ? 1000 * kSuiteSeconds / speed : 0;  // "max": as soon as one is checked
    const auto suiteDone = [&] { return suite && wall.elapsed() >= suiteWallMs && checked > 0; };
    while (crawling() && !suiteDone()) {
        ++cycles;
        // Walking: the robot learns, the panel refreshes (and downloads tables that are moving on).
        phase = Phase::Walking;
        monitor.startWalking();
        processUntil([&] { return !crawling(); }, kWalkMs);
        // Stopped, nothing queued, the last move learned from: the tables hold still.
        panel->setRefreshInterval(0);
        monitor.stopWalking();
        processUntil([&] { return monitor.pending() == 0 || !crawling(); }, 20000);
        processFor(20);
        if (!crawling()) break;
        if (!monitor.isConnected()) {  // the panel's timer opens it again
            panel->setRefreshInterval(kRefreshMs);
            processUntil([&] { return monitor.isConnected() || !crawling(); }, 20000);
            continue;
        }
        signalCrawler(SIGUSR1);
        processFor(10);
        phase = Phase::Truth;
        trueRewards.clear();
        panel->downloadTables();
        processUntil([&] { return monitor.pending() == 0 || !crawling(); }, 20000);
        signalCrawler(SIGUSR2);
        panel->setRefreshInterval(kRefreshMs);
        if (trueRewards.empty()) continue;  // not read (the crawler ended, or the line was not clean yet)
        phase = Phase::Checking;
        const long long before = downloads;
        processUntil([&] { return downloads > before || !crawling(); }, 20000);
        memory.emplace_back(wall.elapsed(), residentKb());
    }
    phase = Phase::Walking;
    if (!suite) {
        ASSERT_EQ(crawler.exitStatus(), QProcess::NormalExit);
        EXPECT_EQ(crawler.exitCode(), 0) << "the crawler ran its simulated time";
    }
    const long endKb = residentKb();
    long warmKb = memory.empty() ? endKb : memory.back().second;
    for (const auto& sample : memory)
        if (sample.first >= wall.elapsed() / 10) {
            warmKb = sample.second;
            break;
        }
    const double growth = 100.0 * static_cast<double>(endKb - warmKb) / static_cast<double>(warmKb);
    const robot::LinkStats& s = monitor.stats();
    std::printf(
        "gui soak: %.0f simulated s in %.1f s of wall time, %lld cycles, %lld downloads of R and V, %lld checked "
        "against the robot's, %lld wrong; %lld lost links, %lld failed commands; the last connection's frames good "
        "%llu bad %llu "
        "retried %llu; VmRSS %ld kB after the warm-up, %ld kB at the end (%+.2f %%)\n",
        suite && speed > 0 ? wall.elapsed() * speed / 1000.0 : seconds, wall.elapsed() / 1000.0, cycles, downloads,
        checked, wrong, lostLinks, failures, static_cast<unsigned long long>(s.framesGood),
        static_cast<unsigned long long>(s.framesBad), static_cast<unsigned long long>(s.framesRetried), warmKb, endKb,
        growth);
    ASSERT_FALSE(memory.empty()) << "no cycle read the robot's true tables";
    EXPECT_EQ(wrong, 0);
    EXPECT_GE(checked, 1) << "the noisy line still carries the downloads";
    EXPECT_GT(s.framesBad, 0u) << "the noise reached the decoder";
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer's quarantine of freed blocks grows the resident size by design (robot_soak_test.cpp).
    std::printf("gui soak: the memory bound is checked in the build without AddressSanitizer\n");
#else
    EXPECT_LT(growth, 5.0) << "memory grew after the warm-up";
#endif
}

}  // namespace crawlerlab::gui::testing
