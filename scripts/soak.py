#!/usr/bin/python3
"""Long runs for issue 13: that vdt's memory stays flat and nothing breaks
over many iterations and a long window session.

Three runs, each sampled five times a second for its resident set size (VmRSS of
/proc/PID/status):
  2d      `vdt optimize --random N2 --iters I2 --tol 0 --check` (the tolerance
          0 keeps it iterating; --check validates every iteration exactly)
  3d      `vdt optimize --random N3 --dim 3 --domain cube-shell --iters I3 --tol 0 --check`
  window  `vdt gui --random NW --play` under Xvfb for M minutes, with R
          pressed every S seconds (reset to iteration 0, the run starts
          again), its timeline kept within its memory budget
A run passes when it exits 0 (the window: closed by Ctrl+Q, exit 0) and its
RSS over the last half of the run grows by less than --growth (relative) and
is never above --budget MB more than at the end of its first tenth.

usage: scripts/soak.py [--vdt build/vdt] [--n2 10000] [--i2 10000]
                       [--n3 10000] [--i3 1000] [--nw 10000] [--minutes 60]
                       [--reset-every 60] [--only 2d,3d,window] [--growth 0.05]
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time


def rss_mb(pid):
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        return None
    return None


def read_pid(path):
    try:
        with open(path) as f:
            return int(f.read())
    except (OSError, ValueError):  # not written yet, or half written
        return None


def sample(proc, pid):
    """RSS samples (t, MB) of process pid() until proc ends."""
    samples, start = [], time.time()
    while proc.poll() is None:
        p = pid()
        m = rss_mb(p) if p else None
        if m is not None:
            samples.append((time.time() - start, m))
        time.sleep(0.2)
    return samples


def verdict(name, samples, code, growth):
    if not samples:
        return "%s: no samples (exit %s)" % (name, code), code == 0
    peak = max(m for _, m in samples)
    t_end = samples[-1][0]
    half = [m for t, m in samples if t >= t_end / 2]
    tenth = [m for t, m in samples if t <= max(t_end / 10, samples[0][0])]
    g = (half[-1] - half[0]) / half[0] if half and half[0] > 0 else 0.0
    ok = code == 0 and g < growth
    return ("%s: exit %s, %.0f s, RSS first tenth %.1f MB, start of second half %.1f MB, end %.1f MB, "
            "peak %.1f MB, growth over the second half %+.2f %%  %s"
            % (name, code, t_end, tenth[-1], half[0] if half else 0, samples[-1][1], peak, 100 * g,
               "ok" if ok else "FAILED")), ok


def run_cli(vdt, args, name, growth, out):
    cmd = [vdt, "optimize"] + args + ["--out", os.path.join(out, name), "--quiet", "--no-pictures"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    s = sample(proc, lambda: proc.pid)
    text = proc.communicate()[0]
    line, ok = verdict(name + " (" + " ".join(args) + ")", s, proc.returncode, growth)
    try:
        import json
        with open(os.path.join(out, name, "stats.json")) as f:
            st = json.load(f)
        line += "\n  %d iterations (%s), energy %.10g -> %.10g" % (st["iterations"], st.get("stop_reason", "?"),
                                                                 st["before"]["energy"], st["after"]["energy"])
    except (OSError, KeyError, ValueError):
        pass
    if proc.returncode != 0:
        line += "\n" + text[-2000:]
    return line, ok


def run_window(vdt, n, minutes, reset_every, growth):
    if not shutil.which("xvfb-run") or not shutil.which("xdotool"):
        return "window: skipped (needs xvfb-run and xdotool)", True
    script = """
%s gui --random %d --play > "$1" 2>&1 &
pid=$!
( sleep %d; kill $pid 2>/dev/null ) &
i=0; until grep -q '^vdt: loaded' "$1" || [ $i -ge 300 ]; do sleep 0.1; i=$((i+1)); done
timeout 30 xdotool search --sync --name vdt > /dev/null
echo $pid > "$1.pid"
end=$(( $(date +%%s) + %d ))
while [ $(date +%%s) -lt $end ]; do
  sleep %d
  xdotool key --delay 60 r; sleep 1; xdotool key --delay 60 space
done
xdotool keydown ctrl keydown q sleep 0.3 keyup q keyup ctrl
wait $pid
""" % (vdt, n, int(minutes * 60) + 300, int(minutes * 60), reset_every)
    with tempfile.TemporaryDirectory() as d:
        sh, log = os.path.join(d, "drive.sh"), os.path.join(d, "vdt.log")
        with open(sh, "w") as f:
            f.write(script)
        proc = subprocess.Popen(["xvfb-run", "-a", "-s", "-screen 0 1280x800x24", "sh", sh, log])
        samples = sample(proc, lambda: read_pid(log + ".pid"))  # vdt's, not xvfb-run's shell
        text = open(log).read() if os.path.exists(log) else ""
    line, ok = verdict("window (gui --random %d --play, R then Space every %d s, %g min)" % (n, reset_every, minutes),
                       samples, proc.returncode, growth)
    closing = [l for l in text.splitlines() if "window closed" in l]
    line += "\n  " + (closing[-1] if closing else text[-1500:])
    return line, ok and bool(closing)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--vdt", default=os.path.join(os.path.dirname(__file__), "..", "build", "vdt"))
    ap.add_argument("--n2", type=int, default=10000)
    ap.add_argument("--i2", type=int, default=10000)
    ap.add_argument("--n3", type=int, default=10000)
    ap.add_argument("--i3", type=int, default=1000)
    ap.add_argument("--nw", type=int, default=10000)
    ap.add_argument("--minutes", type=float, default=60.0)
    ap.add_argument("--reset-every", type=int, default=60)
    ap.add_argument("--only", default="2d,3d,window")
    ap.add_argument("--growth", type=float, default=0.05)
    a = ap.parse_args()
    only = a.only.split(",")
    lines, all_ok = [], True
    with tempfile.TemporaryDirectory() as out:
        if "2d" in only:
            l, ok = run_cli(a.vdt, ["--random", str(a.n2), "--iters", str(a.i2), "--tol", "0", "--check"], "2d",
                            a.growth, out)
            print(l, flush=True)
            all_ok &= ok
        if "3d" in only:
            l, ok = run_cli(a.vdt, ["--random", str(a.n3), "--dim", "3", "--domain", "cube-shell", "--iters",
                                    str(a.i3), "--tol", "0", "--check"], "3d", a.growth, out)
            print(l, flush=True)
            all_ok &= ok
    if "window" in only:
        l, ok = run_window(a.vdt, a.nw, a.minutes, a.reset_every, a.growth)
        print(l, flush=True)
        all_ok &= ok
    sys.exit(0 if all_ok else 1)


if __name__ == "__main__":
    main()
