// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "flash_image.h"

#include <QCoreApplication>
#include <QList>

#include "sdk/input_file.h"

namespace crawlerlab::cli {

namespace {
// An AVR's flash is at most 256 KB; an image that claims far more is not one (and would exhaust memory).
const qint64 kMaxImageBytes = 16 * 1024 * 1024;
// A HEX file holds each byte as two characters and a record's overhead: a few times the image.
const qint64 kMaxFileBytes = 64 * 1024 * 1024;
}  // namespace

std::optional<QByteArray> readIntelHex(const QString& path, QString* error) {
    const auto fail = [&](const QString& why) {
        if (error) *error = why;
        return std::nullopt;
    };
    QString reason;
    const std::optional<QByteArray> text = readInputFile(path, kMaxFileBytes, &reason);
    if (!text) return fail(reason);
    QByteArray flash;
    qint64 base = 0;  // from the extended segment (02) and linear (04) address records
    const QList<QByteArray> lines = text->split('\n');
    for (int n = 0; n < lines.size(); ++n) {
        const QByteArray line = lines[n].trimmed();
        if (line.isEmpty()) continue;
        const QString where = QStringLiteral("line %1: ").arg(n + 1);
        const QByteArray bytes = QByteArray::fromHex(line.mid(1));
        if (line[0] != ':' || line.size() % 2 == 0 || bytes.size() < 5 ||
            bytes.toHex().toUpper() != line.mid(1).toUpper())
            return fail(where + QCoreApplication::translate(
                                    "CrawlerLabCli",
                                    "not an Intel HEX record (avrdude's :i format, as the firmware build writes)"));
        const auto byte = [&](int i) { return static_cast<uint8_t>(bytes[i]); };
        const int count = byte(0), type = byte(3);
        if (bytes.size() != count + 5)
            return fail(where +
                        QCoreApplication::translate("CrawlerLabCli", "the record's length does not match its count"));
        uint8_t sum = 0;
        for (char b : bytes) sum = static_cast<uint8_t>(sum + static_cast<uint8_t>(b));
        if (sum != 0) return fail(where + QCoreApplication::translate("CrawlerLabCli", "the checksum does not add up"));
        const qint64 address = base + (byte(1) << 8 | byte(2));
        if (type == 0) {
            if (address + count > kMaxImageBytes)
                return fail(where + QCoreApplication::translate("CrawlerLabCli", "the image goes beyond 16 MB"));
            if (flash.size() < address + count) flash.append(address + count - flash.size(), char(0xFF));
            for (int i = 0; i < count; ++i) flash[address + i] = bytes[4 + i];
        } else if (type == 1) {
            return flash;
        } else if (type == 2 && count == 2) {
            base = qint64(byte(4) << 8 | byte(5)) << 4;
        } else if (type == 4 && count == 2) {
            base = qint64(byte(4) << 8 | byte(5)) << 16;
        } else if (type != 3 && type != 5) {  // start addresses: nothing to write
            return fail(where + QCoreApplication::translate("CrawlerLabCli", "an unknown record type"));
        }
    }
    return fail(QCoreApplication::translate("CrawlerLabCli", "the end-of-file record is missing (a truncated file?)"));
}

int avrVectorCount(const QByteArray& flash) {
    int count = 0;
    // `jmp k` is 1001 010k kkkk 110k, stored little-endian: its low byte ends in 110x, its high byte is 0x94/0x95.
    while ((count + 1) * 4 <= flash.size() && (static_cast<uint8_t>(flash[count * 4]) & 0x0E) == 0x0C &&
           (static_cast<uint8_t>(flash[count * 4 + 1]) & 0xFE) == 0x94)
        ++count;
    return count;
}

}  // namespace crawlerlab::cli
