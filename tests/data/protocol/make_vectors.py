#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Writes vectors.txt: wire frames of the robot link with their decoded fields.

An implementation of docs/protocol.md independent of the C++ codec (struct
packing, a bitwise CRC written from the CRC-16/CCITT-FALSE definition, COBS
from Cheshire & Baker), so that the host test and the firmware test in simavr
check the codec against the specification rather than against itself.
Run: python3 tests/data/protocol/make_vectors.py > tests/data/protocol/vectors.txt
With --crc32 the same frames end in the CRC-16 and then the CRC-32 (zlib's, the
check a Hello negotiates): python3 ... --crc32 > tests/data/protocol/vectors_crc32.txt
"""
import struct
import sys
import zlib

BOTH_CHECKS = "--crc32" in sys.argv[1:]

VERSION = 1
RESPONSE, NAK, MORE, UNSOLICITED = 0x01, 0x02, 0x04, 0x08
TYPES = {"Hello": 1, "GetStatus": 2, "StartWalking": 3, "StopWalking": 4, "ReadTable": 5, "WriteTableBegin": 6,
         "WriteTableChunk": 7, "WriteTableCommit": 8, "SetGamma": 9, "SetEpsilon": 10, "SetAlpha": 11,
         "ReadCounter": 12, "ResetCounter": 13, "SetTelemetry": 14, "Telemetry": 15, "RemoteStep": 16,
         "SetAlgorithm": 17, "ResetLearning": 18, "SaveToEeprom": 19, "SetExploration": 20, "SetSeed": 21,
         "GetServoStatus": 22}


def crc16(data: bytes) -> int:
    crc = 0xFFFF
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc


def cobs(data: bytes) -> bytes:
    out, block = bytearray(), bytearray()
    for byte in data:
        if byte == 0:
            out += bytes([len(block) + 1]) + block
            block = bytearray()
        else:
            block.append(byte)
            if len(block) == 254:
                out += b"\xff" + block
                block = bytearray()
    return bytes(out + bytes([len(block) + 1]) + block)


def frame(type_name: str, seq: int, flags: int, payload: bytes) -> bytes:
    body = bytes([(VERSION << 6) | TYPES[type_name], seq, flags]) + payload + bytes([len(payload)])
    covered = body
    body += struct.pack("<H", crc16(covered))
    if BOTH_CHECKS:
        body += struct.pack("<I", zlib.crc32(covered) & 0xFFFFFFFF)
    return b"\x00" + cobs(body) + b"\x00"


VECTORS = []


def vector(name, type_name, seq, flags, payload, **fields):
    text = f"type={type_name} seq={seq} flags={flags}"
    for key, value in fields.items():
        text += f" {key}={value}"
    VECTORS.append((name, frame(type_name, seq, flags, payload), text))


assert crc16(b"123456789") == 0x29B1

# Commands without payload.
for i, name in enumerate(["Hello", "GetStatus", "StartWalking", "StopWalking", "ReadCounter", "ResetCounter",
                          "ResetLearning", "SaveToEeprom"]):
    vector(f"{name[0].lower() + name[1:]}_command", name, i + 1, 0, b"")
# Commands with payload.
vector("read_rewards_from_0", "ReadTable", 10, 0, struct.pack("<BHH", 0, 0, 100), table=0, offset=0, count=100)
vector("read_values_from_15", "ReadTable", 11, 0, struct.pack("<BHH", 1, 15, 10), table=1, offset=15, count=10)
vector("write_rewards_begin", "WriteTableBegin", 12, 0, struct.pack("<BHH", 0, 100, 0xBEEF), table=0, count=100,
       crc=0xBEEF)
rewards = struct.pack("<4h", 0, -3, 32, 256)
vector("write_rewards_chunk", "WriteTableChunk", 13, 0, struct.pack("<BH", 0, 30) + rewards, table=0, offset=30,
       count=4, data=rewards.hex())
vector("write_rewards_commit", "WriteTableCommit", 14, 0, b"\x00", table=0)
vector("set_gamma_0_9", "SetGamma", 15, 0, struct.pack("<H", round(0.9 * 32768)), value=round(0.9 * 32768))
vector("set_epsilon_1", "SetEpsilon", 16, 0, struct.pack("<H", 0x8000), value=0x8000)
vector("set_alpha_0_1", "SetAlpha", 17, 0, struct.pack("<H", round(0.1 * 32768)), value=round(0.1 * 32768))
vector("telemetry_on", "SetTelemetry", 18, 0, b"\x01", enabled=1)
vector("remote_step_left", "RemoteStep", 19, 0, b"\x02", action=2)
vector("choose_q_learning", "SetAlgorithm", 20, 0, b"\x01", algorithm=1)
vector("choose_epsilon_greedy", "SetExploration", 21, 0, b"\x00", exploration=0)
vector("choose_counter_exploration", "SetExploration", 22, 0, b"\x01", exploration=1)
vector("set_seed", "SetSeed", 23, 0, struct.pack("<I", 0xC0FFEE42), seed=0xC0FFEE42)
vector("sequence_number_zero", "StartWalking", 0, 0, b"")
vector("sequence_number_255", "StopWalking", 255, 0, b"")
# Responses.
# Capabilities: on-board learning, telemetry, remote steps, EEPROM (0x1F), the counter rule (0x20) and the
# CRC-32 frame check (0x80).
hello = bytes([1, 0, 4, 0, 5, 5]) + struct.pack("<H", 0xBF) + bytes([64, 1, 1, 1, 0])
vector("hello_reply", "Hello", 1, RESPONSE, hello,
       protocol=1, fw_major=0, fw_minor=4, fw_patch=0, rows=5, cols=5, caps=0xBF, max_payload=64, reward_enc=1,
       value_enc=1, param_enc=1)
vector("status_reply", "GetStatus", 2, RESPONSE, struct.pack("<BBHHHiIH", 3, 0, 29491, 3277, 0, -1234, 70000, 12),
       mode=3, algorithm=0, gamma=29491, epsilon=3277, alpha=0, counter=-1234, steps=70000, state=12)
vector("status_reply_counter_rule", "GetStatus", 2, RESPONSE,
       struct.pack("<BBHHHiIH", 5, 1, 29491, 3277, 16384, 0, 66, 7),
       mode=5, algorithm=1, gamma=29491, epsilon=3277, alpha=16384, counter=0, steps=66, state=7)
vector("ack_start", "StartWalking", 3, RESPONSE, b"")
values = struct.pack("<3i", 0, 65536, -98304)  # 0, 1.0, -1.5 in Q16.16
vector("values_chunk_more", "ReadTable", 11, RESPONSE | MORE, struct.pack("<BH", 1, 15) + values, table=1,
       offset=15, count=3, data=values.hex())
rewards_last = struct.pack("<2h", -32768, 32767)
vector("rewards_chunk_last", "ReadTable", 10, RESPONSE, struct.pack("<BH", 0, 98) + rewards_last, table=0,
       offset=98, count=2, data=rewards_last.hex())
vector("counter_reply", "ReadCounter", 5, RESPONSE, struct.pack("<i", 123456), counter=123456)
vector("counter_reply_negative", "ReadCounter", 6, RESPONSE, struct.pack("<i", -7), counter=-7)
vector("remote_step_reply", "RemoteStep", 19, RESPONSE, struct.pack("<IHBHhi", 41, 12, 2, 11, 32, 500), step=41,
       state=12, action=2, next=11, reward=32, counter=500)
vector("telemetry", "Telemetry", 200, UNSOLICITED, struct.pack("<IHBHhi", 1000, 0, 1, 5, -3, -20), step=1000,
       state=0, action=1, next=5, reward=-3, counter=-20)
vector("nak_out_of_order", "WriteTableChunk", 13, RESPONSE | NAK, struct.pack("<BH", 6, 60), code=6, detail=60)
vector("nak_out_of_range", "SetGamma", 15, RESPONSE | NAK, struct.pack("<BH", 3, 1), code=3, detail=1)
vector("nak_busy", "RemoteStep", 19, RESPONSE | NAK, struct.pack("<BH", 4, 0), code=4, detail=0)
vector("nak_unsupported", "SetExploration", 22, RESPONSE | NAK, struct.pack("<BH", 9, 0), code=9, detail=0)

# The laboratory crawler (Hello revision 2, docs/protocol.md "Robot kind" and "Servo status").
vector("getServoStatus_command", "GetServoStatus", 21, 0, b"")
lab_hello = bytes([1, 0, 4, 0, 5, 5]) + struct.pack("<H", 0xFF) + bytes([128, 1, 1, 1, 0]) + bytes([1])
vector("hello_reply_lab", "Hello", 1, RESPONSE, lab_hello,
       protocol=1, fw_major=0, fw_minor=4, fw_patch=0, rows=5, cols=5, caps=0xFF, max_payload=128, reward_enc=1,
       value_enc=1, param_enc=1, robot_kind=1)


def reading(servo_id, error, flags, position, load, decivolts, celsius):
    return struct.pack("<BBBHhBB", servo_id, error, flags, position, load, decivolts, celsius)


# Arm at rest holding 30.0 % counter-clockwise; hand moving, overloaded, pushing 100 % clockwise.
readings = reading(1, 0x00, 0x03, 512, 300, 111, 31) + reading(2, 0x20, 0x07, 1023, -1023, 108, 45)
servo_header = struct.pack("<BBHHHBBB", 1, 2, 3, 4, 5, 2, 2, 0x20)
vector("servo_status_reply", "GetServoStatus", 21, RESPONSE, servo_header + readings,
       layout=1, count=2, faults=3, timeouts=4, retries=5, last_fault=2, last_fault_servo=2, last_fault_error=32,
       readings=readings.hex())
fault_header = struct.pack("<BBHHHBBB", 1, 2, 1, 0, 0, 1, 1, 0)
vector("servo_fault_report", "GetServoStatus", 7, UNSOLICITED, fault_header + readings,
       layout=1, count=2, faults=1, timeouts=0, retries=0, last_fault=1, last_fault_servo=1, last_fault_error=0,
       readings=readings.hex())
vector("nak_servo_status_unsupported", "GetServoStatus", 21, RESPONSE | NAK, struct.pack("<BH", 9, 0), code=9,
       detail=0)
vector("nak_servo_fault", "RemoteStep", 19, RESPONSE | NAK, struct.pack("<BH", 11, 0x0202), code=11, detail=0x0202)

print("# SPDX-License-Identifier: MIT")
print("# Robot link test vectors (docs/protocol.md), written by make_vectors.py"
      + (" --crc32 (CRC-16 then CRC-32)" if BOTH_CHECKS else "") + "; do not edit by hand.")
print("# One vector per line: name | frame bytes in hex, delimiters included | decoded fields.")
print("# Numbers are decimal; data= is the chunk's little-endian element bytes in hex.")
for name, wire, text in VECTORS:
    print(f"{name} | {wire.hex(' ')} | {text}")
