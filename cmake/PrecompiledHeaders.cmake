# SPDX-License-Identifier: MIT
# Qt's headers are most of what a CrawlerLab source costs to compile (a GUI source spends seconds in QtWidgets'
# headers before it reaches its own code), and the test command builds the tree twice (Release and the
# sanitizer build). The targets with many Qt sources parse those headers once, into a precompiled header.
# CRAWLERLAB_PCH=OFF turns it off, e.g. to check that every file includes what it uses.
option(CRAWLERLAB_PCH "Precompile the Qt headers of the big targets" ON)

set(CRAWLERLAB_PCH_CORE
    <algorithm> <functional> <memory> <string> <vector>
    <QtCore/QObject> <QtCore/QString> <QtCore/QStringList> <QtCore/QVariant> <QtCore/QHash> <QtCore/QMap>
    <QtCore/QFile> <QtCore/QDir> <QtCore/QJsonArray> <QtCore/QJsonDocument> <QtCore/QJsonObject>
    <QtCore/QCoreApplication>)

# GUI: the widget headers without Qt Charts, for the precompiled header that app/gui's libraries share
# (crawlerlab_precompile_from), so that it is parsed once rather than once a library. WIDGETS: with Qt Charts.
set(CRAWLERLAB_PCH_GUI ${CRAWLERLAB_PCH_CORE}
    <QtGui/QAction> <QtGui/QImage> <QtGui/QPainter>
    <QtWidgets/QApplication> <QtWidgets/QBoxLayout> <QtWidgets/QComboBox> <QtWidgets/QDockWidget>
    <QtWidgets/QDoubleSpinBox> <QtWidgets/QFormLayout> <QtWidgets/QLabel> <QtWidgets/QMainWindow>
    <QtWidgets/QMessageBox> <QtWidgets/QPushButton> <QtWidgets/QWidget>)
set(CRAWLERLAB_PCH_WIDGETS ${CRAWLERLAB_PCH_GUI}
    <QtCharts/QChartView> <QtCharts/QLineSeries> <QtCharts/QValueAxis>)

# crawlerlab_precompile(TARGET CORE|GUI|WIDGETS [GTEST]): the header set that fits what TARGET links.
function(crawlerlab_precompile target set)
  if(NOT CRAWLERLAB_PCH)
    return()
  endif()
  set(headers ${CRAWLERLAB_PCH_${set}})
  if("GTEST" IN_LIST ARGN)
    list(APPEND headers <gtest/gtest.h>)
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
endfunction()

# crawlerlab_precompile_from(TARGET OWNER): TARGET compiles with OWNER's precompiled header. GCC takes it only
# when TARGET defines every macro OWNER was compiled with (Qt's QT_<MODULE>_LIB among them), so TARGET must
# link at least what OWNER links; otherwise GCC says "not used" (-Winvalid-pch) and parses the headers itself.
function(crawlerlab_precompile_from target owner)
  if(NOT CRAWLERLAB_PCH)
    return()
  endif()
  target_precompile_headers(${target} REUSE_FROM ${owner})
endfunction()
