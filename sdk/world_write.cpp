// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// worldToJson(): the canonical text of a world. Written by hand rather than
// with QJsonDocument so that matrices keep one grid row per line (a student
// can read the reward table as a table) and floats are written with the
// fewest digits that read back as the same float (-0.04, not -0.03999999910593033).
#include <QJsonArray>
#include <QJsonDocument>

#include "sdk/world_file.h"

namespace crawlerlab {

namespace {

QByteArray number(core::Value v) {
    if (!core::isFiniteValue(v)) return QByteArrayLiteral("null");  // not a world; parseWorld() will say so
    // Whole numbers as integers: 'g' with few digits would write 10 as 1e+01. The range test comes first:
    // converting a float beyond qint64 (a reward of 9.3e18 is a valid one) is undefined behaviour.
    if (v > -1e9f && v < 1e9f && v == static_cast<core::Value>(static_cast<qint64>(v)))
        return QByteArray::number(static_cast<qint64>(v));
    for (int digits = 1; digits < 9; ++digits) {
        const QByteArray text = QByteArray::number(static_cast<double>(v), 'g', digits);
        if (static_cast<core::Value>(text.toDouble()) == v) return text;
    }
    return QByteArray::number(static_cast<double>(v), 'g', 9);
}

QByteArray quoted(const QString& text) {
    // QJsonDocument knows JSON string escaping; borrow it and drop the brackets.
    const QByteArray array = QJsonDocument(QJsonArray{text}).toJson(QJsonDocument::Compact);
    return array.mid(1, array.size() - 2);
}

QByteArray cellText(core::StateId s, int cols) {
    return '[' + QByteArray::number(s / cols) + ", " + QByteArray::number(s % cols) + ']';
}

char cellChar(const World& w, core::StateId s) {
    const core::CellKind kind = s < static_cast<core::StateId>(w.cells.size()) ? w.cells[s] : core::CellKind::Free;
    switch (kind) {
    case core::CellKind::Wall: return '#';
    case core::CellKind::Terminal: return 'T';
    case core::CellKind::Cliff: return 'C';
    default: return s == w.start ? 'S' : '.';
    }
}

// A rows x cols matrix, one row per line, indented by `indent`.
void matrix(QByteArray& out, const World& w, const std::vector<core::Value>& values, int offset, int stride,
            const QByteArray& indent) {
    out += "[\n";
    for (int r = 0; r < w.rows; ++r) {
        out += indent + "  [";
        for (int c = 0; c < w.cols; ++c) {
            const size_t i = static_cast<size_t>((r * w.cols + c) * stride + offset);
            out += number(i < values.size() ? values[i] : 0);
            if (c + 1 < w.cols) out += ", ";
        }
        out += r + 1 < w.rows ? "],\n" : "]\n";
    }
    out += indent + "]";
}

bool anyNonZero(const std::vector<core::Value>& v) {
    for (core::Value x : v)
        if (x != 0) return true;
    return false;
}

}  // namespace

QByteArray worldToJson(const World& w) {
    QByteArray out = "{\n";
    out += "  \"format\": \"crawlerlab.world\",\n  \"version\": 1,\n";
    out += "  \"name\": " + quoted(w.name) + ",\n";
    out += "  \"description\": " + quoted(w.description) + ",\n";
    out += "  \"rows\": " + QByteArray::number(w.rows) + ",\n  \"cols\": " + QByteArray::number(w.cols) + ",\n";
    out += "  \"map\": [\n";
    for (int r = 0; r < w.rows; ++r) {
        QByteArray line;
        for (int c = 0; c < w.cols; ++c) line += cellChar(w, w.stateAt(r, c));
        out += "    \"" + line + (r + 1 < w.rows ? "\",\n" : "\"\n");
    }
    out += "  ],\n";
    out += QByteArray("  \"edges\": ") + (w.edges == core::EdgeRule::Bounce ? "\"bounce\"" : "\"block\"") + ",\n";
    out += "  \"slip\": " + number(w.slip) + ",\n";
    out += "  \"rewards\": {\n";
    for (int a = 0; a < core::kActionCount; ++a) {
        out += QByteArray("    \"") + core::actionName(a) + "\": ";
        matrix(out, w, w.rewards, a, core::kActionCount, "    ");
        out += a + 1 < core::kActionCount ? ",\n" : "\n";
    }
    out += "  }";
    // Optional parts are left out when they change nothing, as a student would write the file.
    if (anyNonZero(w.arrive)) {
        out += ",\n  \"arrive\": ";
        matrix(out, w, w.arrive, 0, 1, "  ");
    }
    if (!w.jumps.empty()) {
        out += ",\n  \"jumps\": [\n";
        for (size_t i = 0; i < w.jumps.size(); ++i) {
            const core::Jump& j = w.jumps[i];
            out += "    {\"from\": " + cellText(j.from, w.cols) + ", \"to\": " + cellText(j.to, w.cols) +
                   ", \"reward\": " + number(j.reward) + (i + 1 < w.jumps.size() ? "},\n" : "}\n");
        }
        out += "  ]";
    }
    bool windy = false;
    for (int8_t push : w.wind) windy = windy || push != 0;
    if (windy) {
        out += ",\n  \"wind\": [";
        for (size_t c = 0; c < w.wind.size(); ++c) out += (c ? ", " : "") + QByteArray::number(w.wind[c]);
        out += "]";
    }
    out += "\n}\n";
    return out;
}

}  // namespace crawlerlab
