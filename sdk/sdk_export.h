// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

#include <QtCore/qglobal.h>

#if defined(CRAWLERLAB_SDK_LIBRARY)
#define CRAWLERLAB_SDK_EXPORT Q_DECL_EXPORT
#else
#define CRAWLERLAB_SDK_EXPORT Q_DECL_IMPORT
#endif
