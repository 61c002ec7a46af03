// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// How a plugin ends a run with a message for the student, for a problem of the
// setup rather than of the plugin (value iteration's values diverge at γ = 1).
// The stepper shows what() as it is; any other exception is reported as a
// plugin bug ("a plugin threw an exception: ...").
#include <stdexcept>

#include "sdk/sdk_export.h"

namespace crawlerlab {

class CRAWLERLAB_SDK_EXPORT RunStopped : public std::runtime_error {
public:
    /** `message` in UTF-8, one line, saying what happened and what to change. */
    explicit RunStopped(const char* message) : std::runtime_error(message) {}
    // Out of line (stepper.cpp, where it is caught), so the type has one identity in the SDK and every plugin.
    ~RunStopped() override;
};

/**
 * An exception that an environment threw in a call an agent made through EnvironmentInfo (availableActions);
 * the stepper names the environment. what() is the environment's own message, or empty for a non-standard one.
 */
class CRAWLERLAB_SDK_EXPORT EnvironmentCallFailed : public std::runtime_error {
public:
    EnvironmentCallFailed(const char* function, const char* message)
        : std::runtime_error(message ? message : ""), function_(function), known_(message != nullptr) {}
    ~EnvironmentCallFailed() override;
    const char* function() const { return function_; }
    /** Whether the environment threw a std::exception (else what() is empty). */
    bool known() const { return known_; }

private:
    const char* function_;
    bool known_;
};

}  // namespace crawlerlab
