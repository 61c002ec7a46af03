// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The four fuzz targets as plain functions: libFuzzer calls them through
// LLVMFuzzerTestOneInput, the GoogleTest suite (tests/fuzz) over the seed
// corpora and the regression inputs. A failed check prints what and aborts.
#include <cstddef>
#include <cstdint>

namespace crawlerlab::fuzz {

void worldFileOneInput(const uint8_t* data, size_t size);
void sessionFileOneInput(const uint8_t* data, size_t size);
void protocolOneInput(const uint8_t* data, size_t size);
void dynamixelOneInput(const uint8_t* data, size_t size);

}  // namespace crawlerlab::fuzz

/** Defines the libFuzzer entry point for `function`, unless the suite compiles the target (CRAWLERLAB_FUZZ_NO_ENTRY).
 */
#ifdef CRAWLERLAB_FUZZ_NO_ENTRY
#define CRAWLERLAB_FUZZ_ENTRY(function)
#else
#define CRAWLERLAB_FUZZ_ENTRY(function)                                       \
    extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { \
        function(data, size);                                                 \
        return 0;                                                             \
    }
#endif
