"""A DISCON host in pure Python (ctypes, standard library only), as ROSCO's toolbox drives a controller.

    python ctypes_host.py JOB.json RESULT.json

JOB: {"library": path, "watch": [records], "turbines": [{"infile": path, "root": path,
"steps": [{"status": s, "records": {"rec": value, ...}}, ...]}, ...]}.  The turbines run one
after the other in this process; RESULT gets, per turbine, one [aviFAIL, avcMSG, [watched
values]] per call, and the Python version.  Run by tests/test_library_any_host.py with
interpreters of other environments and versions, which have neither numpy nor discon_py.
"""
import ctypes
import json
import sys

N_RECORDS = 3300
MSG_SIZE = 4096


def main(job_path: str, result_path: str) -> int:
    job = json.load(open(job_path))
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
    json.dump({"python": sys.version.split()[0], "executable": sys.executable, "turbines": results},
              open(result_path, "w"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
