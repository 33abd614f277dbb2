#!/usr/bin/env python3
"""Writes the seed corpus tests/fuzz/corpus/<target>/: tiny hand-made inputs, one per format
feature, a few KB in all (nothing is copied from the real logs). Run from anywhere:
    python3 tests/fuzz/make_seeds.py
The files are committed; rerun only when the formats change."""
import gzip
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def put(target, name, data):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


# --- CARMEN ---------------------------------------------------------------------------------
def flaser(ranges, t):
    return "FLASER %d %s 1 2 0.1 1 2 0.1 %s host %s\n" % (
        len(ranges), " ".join(ranges), t, t)


carmen = (
    "# CARMEN log\n"
    "PARAM laser_front_laser_fov 180 nohost 0\n"
    "PARAM laser_front_laser_resolution 45 nohost 0\n"
    "PARAM robot_front_laser_max 50 nohost 0\n"
    "PARAM robot_frontlaser_offset 0.2 nohost 0\n"
    "ODOM 1 2 0.1 0 0 0 1.0 host 1.0\n"
    + flaser(["1.5", "2", "50", "0", "-1"], "1.0")
    + flaser(["1.5", "2", "3", "4", "5"], "0.5")  # time steps back
    + "ROBOTLASER1 0 -1.57 3.14 0.785 50 0.01 0 5 1 2 3 4 5 0 "
      "1 2 0.1 1 2 0.1 0 0 0.5 0.5 0 2.0 host 2.0\n"
    "NEFF 1 2 3\n")
put("carmen_reader", "flaser_param_odom.log", carmen)
put("carmen_reader", "bad_lines.log",
    "FLASER 3 1 2 0 0 0 0 0 0 1 host 1\n"
    "FLASER x\nODOM 1 2\nPARAM a\n"
    + flaser(["1", "nan", "2"], "3")
    + flaser(["1", "1e999", "2"], "4")
    + "FLASER 2 1 2 0 0 0 0 0 0 5 host 5\r\n")
put("carmen_reader", "same_times.log.gz",
    gzip.compress((flaser(["1", "2"], "0") * 3).encode(), mtime=0))

# --- Victoria Park (LASER.txt NUL DRS.txt) --------------------------------------------------
record = "1.5\t" + "\t".join(["5"] * 180 + ["81.91"] + ["6"] * 180) + "\t"
drs = "0.5\t 1.000\t0.0000\r\n1.0\t 1.000\t0.0100\r\nx y\n3.0 1 0\n"
put("victoria_park_reader", "one_record.txt", record + "\0" + drs)
put("victoria_park_reader", "truncated.txt", record[:200] + "\0" + drs[:20])

# --- native LMS recording -------------------------------------------------------------------
def crc16(data):
    crc, prev = 0, 0
    for b in data:
        carry = crc & 0x8000
        crc = (crc & 0x7FFF) << 1
        if carry:
            crc ^= 0x8005
        crc ^= b | (prev << 8)
        crc &= 0xFFFF
        prev = b
    return crc


def frame(address, payload):
    head = bytes([0x02, address, len(payload) & 0xFF, len(payload) >> 8]) + bytes(payload)
    c = crc16(head)
    return head + bytes([c & 0xFF, c >> 8])


def le16(v):
    return [v & 0xFF, v >> 8]


def measured(values, partial_index=None, mm=False):
    count = len(values) | (0x4000 if mm else 0)
    if partial_index is not None:
        count |= 0x2000 | (partial_index << 11)
    p = [0xB0] + le16(count)
    for v in values:
        p += le16(v)
    return p + [0x10]


variant_100x1 = frame(0x80, [0xBB, 0x01] + le16(100) + le16(100) + [0x10])
scan_100 = frame(0x80, measured([(100 + 7 * i) % 8192 for i in range(101)]))
config = frame(0x80, [0xF4] + [0] * 5 + [0x03] + [0] * 28 + [0x10])
native = ("PARKMAP_LMS 1\n# seed\n"
          "SESSION 0 variant=100x1 units=cm mode=0 baud=38400 port=/dev/pts/1\n"
          "ODOM 0.05 1 2 0.1\n"
          "LMS 0.1 %s\n" % scan_100.hex()
          + "LMS 0.2 %s\n" % variant_100x1.hex()
          + "SESSION 0.3 variant=180x0.5 units=mm mode=3\n"
          "LMS 0.4 0280\nODOM x\nFOO 1\n")
put("native_log_reader", "session_scan_odom.txt", native)
put("native_log_reader", "gzip.txt.gz", gzip.compress(native.encode(), mtime=0))

# --- LMS byte stream (first byte: mode, see fuzz_targets.h) -----------------------------------
ack, nak = bytes([0x06]), bytes([0x15])
put("lms_decoder", "replies.bin",
    bytes([0x00]) + ack + variant_100x1 + b"\x02\x80\xff" + scan_100 + config + nak)
put("lms_decoder", "chunked_flush.bin", bytes([0x2A]) + b"\x02\x80\x10\x03junk" + scan_100)
partials = b"".join(
    frame(0x80, measured([300 + i for i in range(101)], partial_index=k)) for k in (0, 2))
put("lms_decoder", "interlaced.bin",
    bytes([0x04]) + frame(0x80, [0xBB, 0x01] + le16(100) + le16(50) + [0x10]) + partials)
put("lms_decoder", "requests.bin",
    bytes([0x01]) + frame(0x00, [0x20, 0x24]) + frame(0x00, [0x3B] + le16(180) + le16(50)))

# --- params JSON ------------------------------------------------------------------------------
put("params_json", "partial.json", json.dumps(
    {"vehicle": {"length_m": 4.2}, "slam": {"particles": 50}, "gating": {}}))
put("params_json", "bad_types.json", json.dumps(
    {"vehicle": {"length_m": "long"}, "slam": {"particles": 1.5}, "nope": 1,
     "histogram": [1, 2]}))
put("params_json", "out_of_range.json", '{"vehicle": {"length_m": -1e400, "width_m": 1e9}}')
put("params_json", "broken.json", '{"vehicle": {"length_m": 4.5,')

# --- any log through open_log ---------------------------------------------------------------
put("log_open", "carmen.log", carmen)
put("log_open", "native.txt", native)
put("log_open", "dpslam.log", "Odometry 0 0 0\nLaser 3 1 2 3\n")
put("log_open", "garbage.bin", bytes(range(256)))
