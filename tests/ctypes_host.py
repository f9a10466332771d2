"""A DISCON host in pure Python (ctypes, standard library only), as ROSCO's toolbox drives a controller.

    python ctypes_host.py JOB.json RESULT.json

JOB: {"library": path, "watch": [records], "turbines": [{"infile": path, "root": path,
"steps": [{"status": s, "records": {"rec": value, ...}}, ...]}, ...]}.  The turbines run one
after the other in this process; RESULT gets, per turbine, one [aviFAIL, avcMSG, [watched
values]] per call, the Python version, whether any discon_py module was imported into this
process, the modules imported, and the libpython files mapped into it (/proc/self/maps) before the library was loaded
and after the calls.  Run by tests/test_library_any_host.py with
interpreters of other environments and versions, which have neither numpy nor discon_py.
"""
import ctypes
import json
import sys

N_RECORDS = 3300
MSG_SIZE = 4096


def mapped(text: str) -> list:
    """The files mapped into this process whose path contains ``text``."""
    try:
        with open("/proc/self/maps") as f:
            return sorted({line.split(None, 5)[5].strip() for line in f
                           if len(line.split(None, 5)) == 6 and text in line.split(None, 5)[5]})
    except OSError:
        return ["(no /proc/self/maps)"]


def main(job_path: str, result_path: str) -> int:
    job = json.load(open(job_path))
    before = mapped("libpython")
    lib = ctypes.CDLL(job["library"])
    results = []
    for turbine in job["turbines"]:
        swap = (ctypes.c_float * N_RECORDS)()
        infile = turbine["infile"].encode()
        outname = ctypes.create_string_buffer((turbine["root"] + ".SrvD").encode(), 1024)
        swap[128] = N_RECORDS
        swap[48] = MSG_SIZE
        swap[49] = len(infile) + 1
        swap[50] = len(outname.value) + 1
        msg = ctypes.create_string_buffer(MSG_SIZE)
        fail = ctypes.c_int(0)
        calls = []
        for step in turbine["steps"]:
            for rec, value in step["records"].items():
                swap[int(rec) - 1] = value
            swap[0] = step["status"]
            msg.value = b""
            lib.DISCON(swap, ctypes.byref(fail), infile, outname, msg)
            calls.append([fail.value, msg.value.decode("utf-8", "replace"), [swap[r - 1] for r in job["watch"]]])
        results.append(calls)
    json.dump({"python": sys.version.split()[0], "executable": sys.executable, "turbines": results,
               "discon_py_imported": any(m == "discon_py" or m.startswith("discon_py.") for m in sys.modules),
               "modules": sorted(sys.modules),
               "libpython_mapped_before": before, "libpython_mapped": mapped("libpython")}, open(result_path, "w"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
