// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/json_duplicate_keys.h"

#include <QSet>
#include <vector>

namespace crawlerlab {

namespace {

// A small scanner over valid JSON: it follows the nesting and reads object keys, and skips everything else.
class Scanner {
public:
    explicit Scanner(const QByteArray& json) : json_(json) {}

    QString run() {
        skipSpace();
        if (!value(QString())) return duplicate_;
        while (!stack_.empty()) {
            skipSpace();
            if (at_ >= json_.size()) return QString();
            const char c = json_[at_++];
            Frame& top = stack_.back();
            if (c == '}' || c == ']') {
                stack_.pop_back();
                continue;
            }
            if (c != ',') return QString();
            if (!element(top)) return duplicate_;
        }
        return QString();
    }

private:
    struct Frame {
        bool object;
        QString path;
        QSet<QString> keys;
        int index = 0;
    };

    void skipSpace() {
        while (at_ < json_.size() &&
               (json_[at_] == ' ' || json_[at_] == '\t' || json_[at_] == '\n' || json_[at_] == '\r'))
            ++at_;
    }

    // The next element of `frame` (after its opening bracket or a comma); false to stop the scan.
    bool element(Frame& frame) {
        skipSpace();
        if (!frame.object) return value(QStringLiteral("%1[%2]").arg(frame.path).arg(frame.index++));
        QString key;
        if (!string(&key)) return false;
        const QString path = frame.path.isEmpty() ? key : frame.path + QLatin1Char('.') + key;
        if (frame.keys.contains(key)) {
            duplicate_ = path;
            return false;
        }
        frame.keys.insert(key);
        skipSpace();
        if (at_ >= json_.size() || json_[at_] != ':') return false;
        ++at_;
        skipSpace();
        return value(path);
    }

    // A value at `path`: a container is opened (its elements follow in run()), anything else is skipped.
    bool value(const QString& path) {
        if (at_ >= json_.size()) return false;
        const char c = json_[at_];
        if (c == '{' || c == '[') {
            ++at_;
            stack_.push_back({c == '{', path, {}, 0});
            skipSpace();
            if (at_ < json_.size() && json_[at_] == (c == '{' ? '}' : ']')) return true;  // empty: run() closes it
            return element(stack_.back());
        }
        if (c == '"') return string(nullptr);
        while (at_ < json_.size() && json_[at_] != ',' && json_[at_] != '}' && json_[at_] != ']' && json_[at_] != ' ' &&
               json_[at_] != '\n' && json_[at_] != '\r' && json_[at_] != '\t')
            ++at_;
        return true;
    }

    // A string; its decoded text goes to `out` when that is not null (a key: "a" and "\u0061" are one key).
    bool string(QString* out) {
        if (at_ >= json_.size() || json_[at_] != '"') return false;
        ++at_;
        qsizetype runStart = at_;
        const auto flush = [&] {
            if (out) *out += QString::fromUtf8(json_.constData() + runStart, at_ - runStart);
        };
        while (at_ < json_.size()) {
            const char c = json_[at_];
            if (c == '"') {
                flush();
                ++at_;
                return true;
            }
            if (c != '\\') {
                ++at_;
                continue;
            }
            flush();
            if (at_ + 1 >= json_.size()) return false;
            const char e = json_[at_ + 1];
            at_ += 2;
            if (e == 'u') {
                if (at_ + 4 > json_.size()) return false;
                bool ok = false;
                const ushort unit = json_.mid(at_, 4).toUShort(&ok, 16);
                if (!ok) return false;
                at_ += 4;
                if (out) *out += QChar(unit);  // surrogate pairs come as two escapes, two UTF-16 units
            } else if (out) {
                static const char kFrom[] = "\"\\/bfnrt";
                static const char kTo[] = "\"\\/\b\f\n\r\t";
                for (int i = 0; kFrom[i]; ++i)
                    if (kFrom[i] == e) *out += QLatin1Char(kTo[i]);
            }
            runStart = at_;
        }
        return false;
    }

    const QByteArray& json_;
    qsizetype at_ = 0;
    std::vector<Frame> stack_;
    QString duplicate_;
};

}  // namespace

QString firstDuplicateKey(const QByteArray& json) {
    return Scanner(json).run();
}

}  // namespace crawlerlab
