// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/app/learner.h"

#include "firmware/hal/hal.h"

namespace crawlerlab {
namespace firmware {

namespace proto = core::protocol;

namespace {

const core::CompactGrid kGrid = {kRows, kCols};
const uint16_t kSaveMagic = 0xC3A1;
const uint8_t kSaveLayout = 1;
// Q16.16 on the wire, Q.6 in the table.
const int kQWireShift = 16 - core::kQFractionBits;

struct SavedHeader {
    uint16_t magic;
    uint8_t layout, rows, cols, algorithm;
    uint16_t gamma, epsilon, alpha;
    uint16_t tableCrc;
};
static_assert(sizeof(SavedHeader) <= kEepromHeaderSize, "the EEPROM header has 16 bytes");

}  // namespace

Learner::Learner()
    : parameters_{kDefaultGamma, kDefaultEpsilon, kDefaultAlpha, static_cast<uint8_t>(proto::Algorithm::ValueIteration)},
      valueIteration_(kGrid, tables_.vi.rewards, tables_.vi.values),
      qLearning_(kGrid, tables_.q) {
    if (kGammaValueTable) valueIteration_.useGammaValues(tables_.vi.gammaValues);
    resetTables();
}

void Learner::resetTables() {
    // Clears the whole union: R and V, or Q.
    uint8_t* bytes = reinterpret_cast<uint8_t*>(&tables_);
    for (uint16_t i = 0; i < sizeof tables_; ++i) bytes[i] = 0;
    valueIteration_.invalidateGammaValues();  // Q-learning shares the bytes; the next sweep recomputes gamma V
}

int Learner::act(uint16_t s, core::Rng& rng) const {
    if (algorithm() == proto::Algorithm::QLearning) return qLearning_.act(s, parameters_.epsilon, rng);
    return valueIteration_.act(s, parameters_.gamma, parameters_.epsilon, rng);
}

void Learner::learn(uint16_t s, int action, int16_t reward, uint16_t next) {
    if (algorithm() == proto::Algorithm::QLearning) {
        qLearning_.learn(s, action, reward, next, parameters_.alpha, parameters_.gamma);
        return;
    }
    tables_.vi.rewards[s * 4 + action] = reward;  // line 12, then the sweep of lines 13-15
    sweep();
}

int32_t Learner::sweep() {
    hal_mark(true);
    // The variant named, not sweep()'s run-time choice, so the linker drops the other one (about 700 bytes).
    const int32_t residual = kGammaValueTable ? valueIteration_.sweepCached(parameters_.gamma)
                                              : valueIteration_.sweepRollingRows(parameters_.gamma);
    hal_mark(false);
    return residual;
}

void Learner::setAlgorithm(proto::Algorithm algorithm) {
    if (algorithm == this->algorithm()) return;
    parameters_.algorithm = static_cast<uint8_t>(algorithm);
    resetTables();
}

bool Learner::hasTable(uint8_t table) const {
    if (algorithm() == proto::Algorithm::QLearning) return table == static_cast<uint8_t>(proto::TableId::QValues);
    return table == static_cast<uint8_t>(proto::TableId::Rewards) || table == static_cast<uint8_t>(proto::TableId::Values);
}

uint16_t Learner::tableSize(uint8_t table) {
    return table == static_cast<uint8_t>(proto::TableId::Values) ? kStates : kStates * 4;
}

uint8_t Learner::readElement(uint8_t table, uint16_t i, uint8_t* out) const {
    switch (static_cast<proto::TableId>(table)) {
    case proto::TableId::Rewards: proto::writeU16(out, static_cast<uint16_t>(tables_.vi.rewards[i])); return 2;
    case proto::TableId::Values: proto::writeU32(out, static_cast<uint32_t>(tables_.vi.values[i])); return 4;
    default:
        proto::writeU32(out, static_cast<uint32_t>(static_cast<int32_t>(tables_.q[i]) * (1L << kQWireShift)));
        return 4;
    }
}

void Learner::writeElement(uint8_t table, uint16_t i, const uint8_t* in) {
    switch (static_cast<proto::TableId>(table)) {
    case proto::TableId::Rewards: tables_.vi.rewards[i] = proto::readI16(in); break;
    case proto::TableId::Values:
        tables_.vi.values[i] = proto::readI32(in);
        valueIteration_.invalidateGammaValues();  // gamma V(i) no longer matches
        break;
    default: {
        const int32_t q = (proto::readI32(in) + (1L << (kQWireShift - 1))) >> kQWireShift;  // round to nearest
        tables_.q[i] = static_cast<int16_t>(q > core::kInt16Max ? core::kInt16Max : q < core::kInt16Min ? core::kInt16Min : q);
    }
    }
}

void Learner::save() const {
    // R for Algorithm 1 (V follows from R by sweeping), Q for Q-learning: both states * 4 int16.
    const int16_t* table = algorithm() == proto::Algorithm::QLearning ? tables_.q : tables_.vi.rewards;
    SavedHeader header = {kSaveMagic, kSaveLayout, kRows, kCols, parameters_.algorithm, parameters_.gamma,
                          parameters_.epsilon, parameters_.alpha,
                          proto::crc16(reinterpret_cast<const uint8_t*>(table), kSavedTableBytes)};
    hal_eeprom_write(kEepromHeaderSize, table, kSavedTableBytes);
    hal_eeprom_write(0, &header, sizeof header);  // last: a power cut while saving leaves no valid header
}

bool Learner::load() {
    SavedHeader header;
    hal_eeprom_read(0, &header, sizeof header);
    if (header.magic != kSaveMagic || header.layout != kSaveLayout || header.rows != kRows || header.cols != kCols ||
        header.algorithm > static_cast<uint8_t>(proto::Algorithm::QLearning) || header.gamma >= proto::kQ15One)
        return false;
    // Check the CRC while reading into place, then reject without a half-loaded table: read twice.
    uint16_t crc = proto::kCrcInit;
    for (uint16_t i = 0; i < kSavedTableBytes; ++i) {
        uint8_t byte;
        hal_eeprom_read(kEepromHeaderSize + i, &byte, 1);
        crc = proto::crc16Update(crc, byte);
    }
    if (crc != header.tableCrc) return false;
    parameters_ = LearnerParameters{header.gamma, header.epsilon, header.alpha, header.algorithm};
    resetTables();
    int16_t* table = algorithm() == proto::Algorithm::QLearning ? tables_.q : tables_.vi.rewards;
    hal_eeprom_read(kEepromHeaderSize, table, kSavedTableBytes);
    if (algorithm() == proto::Algorithm::ValueIteration) {
        // V is the fixed point of the sweep on R: repeat until nothing changes (gamma^k shrinks the error
        // below one Q16.16 step within a few hundred sweeps at gamma < 1).
        for (uint16_t i = 0; i < 300 && sweep() != 0; ++i) {
        }
    }
    return true;
}

}  // namespace firmware
}  // namespace crawlerlab
