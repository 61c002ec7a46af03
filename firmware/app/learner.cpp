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
const uint8_t kSaveLayout = 2;  // 2: the exploration rule after the CRC
// Q16.16 on the wire, Q.6 in the table.
const int kQWireShift = 16 - core::kQFractionBits;

struct SavedHeader {
    uint16_t magic;
    uint8_t layout, rows, cols, algorithm;
    uint16_t gamma, epsilon, alpha;
    uint16_t tableCrc;
    uint8_t exploration;
};
static_assert(sizeof(SavedHeader) <= kEepromHeaderSize, "the EEPROM header has 16 bytes");

// |V| stays below 2^29 in the sweep (core/compact_learning.cpp); a rescaled V keeps to it.
const int32_t kValueLimit = int32_t(1) << 29;

int16_t saturate16(int32_t v) {
    return static_cast<int16_t>(v > core::kInt16Max ? core::kInt16Max : v < core::kInt16Min ? core::kInt16Min : v);
}

// v * unit / kCompactPlaceholderUnit without leaving the values' range: the first reward that is not 0 turns the
// placeholder unit into the real one, and V (all optimism until then) scales with it (core/reward_range.h).
int32_t rescaleValue(int32_t v, int32_t unit) {
    const int32_t base = v / core::kCompactPlaceholderUnit;
    const int32_t limit = kValueLimit / unit;
    if (base > limit) return kValueLimit;
    if (base < -limit) return -kValueLimit;
    return base * unit;
}

core::CompactRule defaultRule() {
    return kCounterExploration ? core::CompactRule::Counter : core::CompactRule::EpsilonGreedy;
}

}  // namespace

Learner::Learner()
    : parameters_{kDefaultGamma, kDefaultEpsilon, kDefaultAlpha, static_cast<uint8_t>(proto::Algorithm::ValueIteration),
                  static_cast<uint8_t>(defaultRule())},
      explorer_(kGrid, visits_),
      valueIteration_(kGrid, tables_.vi.rewards, tables_.vi.values),
      qLearning_(kGrid, tables_.q) {
    if (kGammaValueTable) valueIteration_.useGammaValues(tables_.vi.gammaValues);
    resetTables();
}

void Learner::resetTables() {
    // Clears the whole union: R and V, or Q.
    uint8_t* bytes = reinterpret_cast<uint8_t*>(&tables_);
    for (uint16_t i = 0; i < sizeof tables_; ++i) bytes[i] = 0;
    if (kCounterExploration) explorer_.reset();
    writeUnvisited();
    valueIteration_.invalidateGammaValues();  // Q-learning shares the bytes; the next sweep recomputes gamma V
}

void Learner::writeUnvisited() {
    if (!kCounterExploration) return;
    const bool counter = exploration() == core::CompactRule::Counter;
    const int16_t r0 = counter ? explorer_.optimism() : 0;
    // Q-learning's untried pairs: rho u / (1 - gamma), the optimism paid forever, in Q.6.
    const int32_t q0 = counter ? static_cast<int32_t>(r0) * (1 << core::kQFractionBits) * 32768 /
                                     (32768 - static_cast<int32_t>(parameters_.gamma))
                               : 0;
    const bool qLearning = algorithm() == proto::Algorithm::QLearning;
    for (uint16_t s = 0; s < kStates; ++s) {
        const core::ActionMask available = core::compactAvailable(kGrid, s);
        for (int a = 0; a < 4; ++a) {
            if (!core::hasAction(available, a) || explorer_.visits(s, a) != 0) continue;
            if (qLearning)
                tables_.q[s * 4 + a] = saturate16(q0);
            else
                tables_.vi.rewards[s * 4 + a] = r0;
        }
    }
}

int Learner::act(uint16_t s, core::Rng& rng) const {
    // Without the counter rule, the learners' own epsilon-greedy: no action values copied to this frame, which
    // the 10x10 image's stack cannot spare (docs/performance.md, "Firmware").
    if (!kCounterExploration) {
        if (algorithm() == proto::Algorithm::QLearning) return qLearning_.act(s, parameters_.epsilon, rng);
        return valueIteration_.act(s, parameters_.gamma, parameters_.epsilon, rng);
    }
    int32_t q[4];
    core::ActionMask available;
    if (algorithm() == proto::Algorithm::QLearning) {
        available = core::compactAvailable(kGrid, s);
        // Q.6 to Q16.16, the scale of the counter rule's bonus (epsilon-greedy does not care).
        for (int a = 0; a < 4; ++a)
            q[a] = static_cast<int32_t>(tables_.q[s * 4 + a]) * (1 << (16 - core::kQFractionBits));
    } else {
        available = valueIteration_.actionValues(s, parameters_.gamma, q);
    }
    return explorer_.choose(exploration(), q, available, s, parameters_.epsilon, rng);
}

void Learner::learn(uint16_t s, int action, int16_t reward, uint16_t next) {
    const bool qLearning = algorithm() == proto::Algorithm::QLearning;
    if (kCounterExploration) {
        const int32_t unitBefore = explorer_.unit();
        const int16_t current = qLearning ? 0 : tables_.vi.rewards[s * 4 + action];
        const core::CompactExplorer::Observation o = explorer_.observe(s, action, reward, current);
        if (!qLearning) tables_.vi.rewards[s * 4 + action] = o.reward;  // line 12, as the running mean
        if (o.unitChanged && exploration() == core::CompactRule::Counter) rescale(o.wasEmpty, unitBefore);
    } else if (!qLearning) {
        tables_.vi.rewards[s * 4 + action] = reward;  // line 12: the last count, as the paper's robot
    }
    if (qLearning) {
        qLearning_.learn(s, action, reward, next, parameters_.alpha, parameters_.gamma);
        return;
    }
    sweep();  // lines 13-15
}

void Learner::rescale(bool wasEmpty, int32_t unitBefore) {
    if (wasEmpty && unitBefore == core::kCompactPlaceholderUnit) {
        const int32_t unit = explorer_.unit();
        if (algorithm() == proto::Algorithm::QLearning) {
            for (uint16_t i = 0; i < kStates * 4; ++i)
                tables_.q[i] = saturate16(static_cast<int32_t>(tables_.q[i]) * unit / core::kCompactPlaceholderUnit);
        } else {
            for (uint16_t s = 0; s < kStates; ++s) tables_.vi.values[s] = rescaleValue(tables_.vi.values[s], unit);
            valueIteration_.invalidateGammaValues();
        }
    }
    writeUnvisited();
}

bool Learner::setExploration(core::CompactRule rule) {
    if (rule == core::CompactRule::Counter && !kCounterExploration) return false;
    if (rule == exploration()) return true;
    parameters_.exploration = static_cast<uint8_t>(rule);
    writeUnvisited();  // the untried pairs: the counter rule's optimism, or Algorithm 1's 0
    return true;
}

void Learner::tableWritten(uint8_t table) {
    if (!kCounterExploration) return;
    if (table == static_cast<uint8_t>(proto::TableId::Rewards)) explorer_.markAllVisited(tables_.vi.rewards);
    if (table == static_cast<uint8_t>(proto::TableId::QValues)) explorer_.markAllVisited(nullptr);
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
    SavedHeader header = {kSaveMagic,
                          kSaveLayout,
                          kRows,
                          kCols,
                          parameters_.algorithm,
                          parameters_.gamma,
                          parameters_.epsilon,
                          parameters_.alpha,
                          proto::crc16(reinterpret_cast<const uint8_t*>(table), kSavedTableBytes),
                          parameters_.exploration};
    hal_eeprom_write(kEepromHeaderSize, table, kSavedTableBytes);
    hal_eeprom_write(0, &header, sizeof header);  // last: a power cut while saving leaves no valid header
}

bool Learner::load() {
    SavedHeader header;
    hal_eeprom_read(0, &header, sizeof header);
    if (header.magic != kSaveMagic || header.layout != kSaveLayout || header.rows != kRows || header.cols != kCols ||
        header.algorithm > static_cast<uint8_t>(proto::Algorithm::QLearning) || header.gamma >= proto::kQ15One ||
        header.exploration > (kCounterExploration ? 1 : 0))
        return false;
    // Check the CRC while reading into place, then reject without a half-loaded table: read twice.
    uint16_t crc = proto::kCrcInit;
    for (uint16_t i = 0; i < kSavedTableBytes; ++i) {
        uint8_t byte;
        hal_eeprom_read(kEepromHeaderSize + i, &byte, 1);
        crc = proto::crc16Update(crc, byte);
    }
    if (crc != header.tableCrc) return false;
    parameters_ = LearnerParameters{header.gamma, header.epsilon, header.alpha, header.algorithm, header.exploration};
    resetTables();
    int16_t* table = algorithm() == proto::Algorithm::QLearning ? tables_.q : tables_.vi.rewards;
    hal_eeprom_read(kEepromHeaderSize, table, kSavedTableBytes);
    // The saved pairs are known: the counter rule neither overwrites them with its optimism nor draws to them.
    if (kCounterExploration) explorer_.markAllVisited(algorithm() == proto::Algorithm::QLearning ? nullptr : table);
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
