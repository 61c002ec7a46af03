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
set(CRAWLERLAB_PCH_WIDGETS ${CRAWLERLAB_PCH_CORE}
    <QtGui/QAction> <QtGui/QImage> <QtGui/QPainter>
    <QtWidgets/QApplication> <QtWidgets/QBoxLayout> <QtWidgets/QComboBox> <QtWidgets/QDockWidget>
    <QtWidgets/QDoubleSpinBox> <QtWidgets/QFormLayout> <QtWidgets/QLabel> <QtWidgets/QMainWindow>
    <QtWidgets/QMessageBox> <QtWidgets/QPushButton> <QtWidgets/QWidget>
    <QtCharts/QChartView> <QtCharts/QLineSeries> <QtCharts/QValueAxis>)

# crawlerlab_precompile(TARGET CORE|WIDGETS [GTEST]): the header set that fits what TARGET links.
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
