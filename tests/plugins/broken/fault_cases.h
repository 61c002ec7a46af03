// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The ways the test-faulty agent (faulty_agent.h) and the test-faulty-environment (faulty_environment.h) break,
// and what every front end must say when they do: the GUI's runner (tests/plugins), `crawlerlab-cli learn`
// (tests/cli) and an experiment (tests/experiment) expect these same words.
//
// Derived by hand. The agent, until it breaks, takes each state's first available action (up, down, left,
// right). On preset:flat (5 x 5, edges block) it starts in state 0 (row 0, column 0), where only down and right
// are available, so it goes down to state 5 (row 1, column 0), where up, down and right are, so it goes up
// again: the odd steps are taken in state 0, the even ones in state 5. Step N is the (N)th call of act(); a
// fault "after K" good steps therefore shows at step K + 1. Up is the first action state 0 does not have.

namespace crawlerlab::testing {

struct FaultCase {
    const char* name;  ///< the plugin's "fault" parameter
    int goodSteps;     ///< the plugin's "after" parameter: act() calls before it breaks
    const char* message;
    /// The fault shows before the first step (the agent's reset or its first snapshot): the Runner's setup, the
    /// CLI's start and an experiment's check refuse the run with the message, instead of stopping it.
    bool atSetup;
};

inline const FaultCase kFaultCases[] = {
    {"throw", 10, "after step 10: the agent test-faulty threw an exception in act(): student bug in act()", false},
    {"nan-residual", 5, "after step 6: the values of the agent test-faulty are no longer finite (NaN or infinity)",
     false},
    {"unavailable-action", 0,
     "in the first step: the agent test-faulty chose up in state 0 (row 0, column 0), which is not available there",
     false},
    {"no-action", 3,
     "after step 3: the agent test-faulty chose no action in state 5 (row 1, column 0), which has actions (up, down, "
     "right)",
     false},
    {"not-an-action", 2,
     "after step 2: the agent test-faulty chose action 7 in state 0 (row 0, column 0), which is none of up, down, "
     "left, "
     "right (0 to 3)",
     false},
    {"throw-in-learn", 4, "after step 4: the agent test-faulty threw an exception in learn(): student bug in learn()",
     false},
    {"throw-in-reset", 0, "at the start: the agent test-faulty threw an exception in reset(): student bug in reset()",
     true},
    {"throw-in-snapshot", 0,
     "before the first step: the agent test-faulty threw an exception in snapshot(): student bug in snapshot()", true},
    {"empty-snapshot", 0,
     "before the first step: the snapshot of the agent test-faulty has 0 entries in values, "
     "expected 25",
     true},
    {"short-snapshot", 0,
     "before the first step: the snapshot of the agent test-faulty has 24 entries in policy, expected 25", true},
    {"nan-value", 0,
     "before the first step: the snapshot of the agent test-faulty has nan in values of state 3 (row 0, column 3)",
     true},
    {"unavailable-in-policy", 0,
     "before the first step: the snapshot of the agent test-faulty has up in its policy for state 0 (row 0, column "
     "0), which has only down, right",
     true},
};

/**
 * Faults that end or freeze the process (a crash signal, exit(), a call that never returns): only a front end that
 * runs the plugin in another process can name them; crawlerlab-cli watches its commands' plugins so (its tests).
 * `message` follows "the run stopped: "; the hang's assumes CRAWLERLAB_PLUGIN_TIMEOUT=1.
 */
inline const FaultCase kProcessFaultCases[] = {
    {"segfault", 10, "after step 10: the agent test-faulty crashed in act() (signal 11, SIGSEGV)", false},
    {"abort", 3, "after step 3: the agent test-faulty crashed in act() (signal 6, SIGABRT)", false},
    {"exit-0", 6, "after step 6: the agent test-faulty ended the process in act() (exit code 0)", false},
    {"hang", 2, "after step 2: the agent test-faulty did not return from act() within 1 s (CRAWLERLAB_PLUGIN_TIMEOUT)",
     false},
    // SIGTERM that nobody sent: the plugin's own, so a crash, not a user's kill.
    {"raise-sigterm", 4, "after step 4: the agent test-faulty crashed in act() (signal 15, SIGTERM)", false},
};

/** The faults of test-faulty-environment, on its 1 x 4 corridor with the good test-faulty agent. */
struct EnvironmentFaultCase {
    const char* name;  ///< the environment's "fault" parameter
    int goodSteps;     ///< its "after" parameter: step() calls before it breaks
    const char* message;
    bool atSetup;
};

// The corridor's states are 0 to 3, left and right (edges block), so the agent goes right from state 0 and left
// (its first action) from state 1: the odd steps in state 0, the even ones in state 1.
inline const EnvironmentFaultCase kEnvironmentFaultCases[] = {
    {"step-throws", 3,
     "after step 3: the environment test-faulty-environment threw an exception in step(): student bug in step()",
     false},
    {"next-off-grid", 3,
     "after step 3: the environment test-faulty-environment went to state 4 after left in state 1 (row 0, column 1), "
     "outside its 4 states",
     false},
    {"nan-reward", 2,
     "after step 2: the environment test-faulty-environment returned a reward that is not a number for right in state "
     "0 "
     "(row 0, column 0)",
     false},
    {"refuses-listed-action", 1,
     "after step 1: the environment test-faulty-environment refused left in state 1 (row 0, column 1), which it lists "
     "as available",
     false},
    {"reset-off-grid", 0,
     "at the start: the environment test-faulty-environment started an episode in state -5, outside its 4 states",
     true},
    // The agent's first snapshot asks the environment for each state's actions, which throws: the exception
    // passes through the agent's call, but it is the environment's.
    {"actions-throw", 0,
     "before the first step: the environment test-faulty-environment threw an exception in availableActions(): "
     "student bug in availableActions()",
     true},
};

}  // namespace crawlerlab::testing
