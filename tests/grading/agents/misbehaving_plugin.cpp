// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// A C++ agent plugin that misbehaves in act() the way MISBEHAVIOUR says (one plugin file per way): a null
// pointer dereference, an endless loop, or allocations until memory runs out; or (4) a static object that takes
// more than the memory limit when the plugin is loaded, before the worker announces the agent. The grader must
// fail the test that meets it with the reason, and go on.
#include <QObject>
#include <chrono>
#include <thread>
#include <vector>

#include "sdk/plugin/agent.h"

namespace crawlerlab::testing {

namespace {

#if MISBEHAVIOUR == 1
int* nowhere() {
    static int* volatile pointer = nullptr;  // volatile: the compiler cannot see that it stays null
    return pointer;
}
#endif

#if MISBEHAVIOUR == 4
// 300 MB when the library is loaded: under a memory limit of 200 MB the allocation throws, out of a static
// constructor, and the worker aborts.
const std::vector<char> kHoardAtLoad(size_t(300) << 20, 'x');
#endif

class MisbehavingAgent : public Agent {
public:
    bool reset(const EnvironmentInfo& environment, QString*) override {
        environment_ = environment;
        return true;
    }
    int act(core::StateId state) override {
#if MISBEHAVIOUR == 1
        return *nowhere();
#elif MISBEHAVIOUR == 2
        for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(50));
#elif MISBEHAVIOUR == 3
        std::vector<std::vector<char> > hoard;
        for (;;) hoard.emplace_back(size_t(1) << 30, 'x');  // a gigabyte at a time
#endif
        return core::firstAction(environment_.availableActions(state));
    }
    void learn(const Transition&) override {}
    AgentSnapshot snapshot() const override {
        return {};
    }
    bool setParameters(const ParameterSet&, QString*) override {
        return true;
    }
    void seed(uint32_t) override {}

private:
    EnvironmentInfo environment_;
};

}  // namespace

class MisbehavingPlugin : public QObject, public AgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_AGENT_PLUGIN_IID FILE "misbehaving.json")
    Q_INTERFACES(crawlerlab::AgentPlugin)

public:
    QString id() const override { return QStringLiteral("test-misbehaving"); }
    QString name() const override { return QStringLiteral("Misbehaving test agent"); }
    ParameterDescriptions parameters() const override { return {}; }
    std::unique_ptr<Agent> create(const ParameterSet&, QString*) const override {
        return std::make_unique<MisbehavingAgent>();
    }
};

}  // namespace crawlerlab::testing

#include "misbehaving_plugin.moc"
