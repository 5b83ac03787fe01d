#!/usr/bin/python3
"""Sample a running process's memory every few seconds (tests/benchmarks/soak).

    sampleRss.py PID LOG OUT.csv [INTERVAL_S]

Writes one row per sample: wall seconds since the sampler started, the
simulated time of the last 'Time = ' line of LOG, VmRSS and VmHWM [kB] from
/proc/PID/status. Stops when the process is gone.
"""
import os
import re
import sys
import time

pid, log, out = int(sys.argv[1]), sys.argv[2], sys.argv[3]
interval = float(sys.argv[4]) if len(sys.argv) > 4 else 3.0
_TIME = re.compile(rb"^Time = (\S+)", re.M)


def lastSimTime():
    """The last 'Time = ' of the log: only its tail is read (the log grows to MBs)."""
    try:
        with open(log, "rb") as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - 65536))
            found = _TIME.findall(f.read())
        return found[-1].decode() if found else "nan"
    except OSError:
        return "nan"


def memory():
    kb = {}
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith(("VmRSS:", "VmHWM:")):
                kb[line.split(":")[0]] = int(line.split()[1])
    return kb.get("VmRSS", -1), kb.get("VmHWM", -1)


t0 = time.monotonic()
with open(out, "w") as f:
    f.write("wall_s,sim_t,rss_kB,hwm_kB\n")
    while True:
        try:
            rss, hwm = memory()
        except OSError:
            break
        f.write(f"{time.monotonic() - t0:.1f},{lastSimTime()},{rss},{hwm}\n")
        f.flush()
        time.sleep(interval)
