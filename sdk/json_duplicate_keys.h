// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// QJsonDocument keeps the last of two equal keys in an object without a word, so a world or experiment file
// with "rows" written twice would load with whichever came last. The readers check the raw text with this
// scanner, and reject a repeated key as they reject an unknown one.
#include <QByteArray>
#include <QString>

#include "sdk/sdk_export.h"

namespace crawlerlab {

/**
 * Where the first key that appears twice in one object of `json` is, as the readers name keys: "rows",
 * "rewards.right", "jumps[1].from" (the repeated key is the last part). Empty when no object repeats a key.
 * `json` should be text QJsonDocument accepted; anything it cannot follow gives an empty result.
 */
CRAWLERLAB_SDK_EXPORT QString firstDuplicateKey(const QByteArray& json);

}  // namespace crawlerlab
