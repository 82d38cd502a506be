#!/usr/bin/python3
"""lion_node against real ROS processes (registered in ctest as ros_node_live).

Starts `roscore -p <free port>`, simulates a short arch-coal-mine bag with `lion simulate`,
runs `lion run` on it offline, then for playback rates 1 and 3: starts lion_node and
`rosbag record` of its outputs, plays the bag with `rosbag play --clock`, and compares.

Checks (rate 1): ~odometry at the IMU rate (200 Hz, within 5 %), every offline odometry
stamp published, the trajectory within 1 cm of the offline one (associated by stamp),
~health published, nothing dropped by the node, `rostopic hz /lion_node/odometry` at the
IMU rate (the Python message classes installed). Checks (rate 3): no error / smoother
reset in ~health, odometry within 0.5 m of offline, no jump between consecutive outputs.
Every process is started in its own process group and killed on any exit path.
Exit 77 (ctest SKIP_RETURN_CODE) only when ROS is genuinely absent.
"""
import argparse
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import xmlrpc.client

SKIP = 77
IMU_RATE = 200.0
LAUNCH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "launch", "lion.launch")
PROCS = []  # (name, Popen) of everything started, for cleanup


class Failure(Exception):
    pass


def log(msg):
    print(msg, flush=True)


def start(name, cmd, env, logdir):
    out = open(os.path.join(logdir, name + ".log"), "w")
    p = subprocess.Popen(cmd, env=env, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                         start_new_session=True)
    PROCS.append((name, p))
    return p


def stop(p, sig=signal.SIGINT, timeout=10.0):
    """Signals the process group, escalating to SIGTERM and SIGKILL."""
    if p.poll() is not None:
        return p.returncode
    for s, t in ((sig, timeout), (signal.SIGTERM, 3.0), (signal.SIGKILL, 3.0)):
        try:
            os.killpg(p.pid, s)
        except ProcessLookupError:
            break
        try:
            return p.wait(timeout=t)
        except subprocess.TimeoutExpired:
            continue
    return p.poll()


def cleanup():
    for name, p in reversed(PROCS):
        stop(p, signal.SIGINT, 5.0)
        # The group may outlive its leader (roscore's rosmaster, rosout).
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
    PROCS.clear()


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def cpu_seconds(pid):
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")  # utime + stime


def wait_for(what, cond, timeout):
    t0 = time.time()
    while time.time() - t0 < timeout:
        try:
            if cond():
                return
        except (OSError, xmlrpc.client.Error):
            pass
        time.sleep(0.1)
    raise Failure("timed out (%.0f s) waiting for %s" % (timeout, what))


def run_checked(cmd, env, what, timeout):
    t0 = time.time()
    r = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=timeout)
    if r.returncode != 0:
        raise Failure("%s failed (exit %d):\n%s" % (what, r.returncode, r.stdout[-3000:]))
    return time.time() - t0


def read_tum(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            rows.append((v[0], v[1:4]))
    return rows


def key(t):
    return int(round(t * 1e6))


def health_values(arr):
    vals = {}
    for st in arr.status:
        for kv in st.values:
            vals[kv.key] = kv.value
    return vals


def online_run(rate, args, env, master, bag, config, logdir, offline, method="lion"):
    """One playback at `rate`; returns the measurements."""
    import rosbag  # Debian's python3-rosbag

    tag = "r%g" % rate + ("" if method == "lion" else "_" + method)
    out_bag = os.path.join(args.work, "online_%s.bag" % tag)
    if os.path.exists(out_bag):
        os.remove(out_bag)
    # lion_node through launch/lion.launch (its params; roslaunch joins the running roscore).
    lenv = dict(env)
    lenv["ROS_PACKAGE_PATH"] = os.path.join(os.path.dirname(os.path.abspath(args.node)), "..", "ros")
    node = start("lion_node_" + tag, ["roslaunch", LAUNCH, "config:=" + config, "method:=" + method], lenv, logdir)
    rec = start("record_" + tag, ["rosbag", "record", "--tcpnodelay", "-O", out_bag, "/lion_node/odometry",
                                  "/lion_node/health", "/lion_node/keyframes", "__name:=lion_recorder"], env, logdir)

    def subscribed():
        _, subs, _ = master.getSystemState("/test")[2]
        subs = {t: n for t, n in subs}
        return (all("/lion_node" in subs.get(t, []) for t in ("/imu/data", "/velodyne_points", "/wheel/odom")) and
                all("/lion_recorder" in subs.get(t, []) for t in ("/lion_node/odometry", "/lion_node/health")))

    wait_for("lion_node and rosbag record to subscribe", subscribed, 30)
    if node.poll() is not None:
        raise Failure("roslaunch exited at start (see %s/lion_node_%s.log)" % (logdir, tag))
    node_pid = xmlrpc.client.ServerProxy(master.lookupNode("/test", "/lion_node")[2]).getPid("/test")[2]
    time.sleep(0.5)  # the publisher links of the recorder connect

    cpu0, wall0 = cpu_seconds(node_pid), time.time()
    play = start("play_" + tag, ["rosbag", "play", "--clock", "-q", "-r", str(rate), "--wait-for-subscribers",
                                 bag, "--topics", "/imu/data", "/velodyne_points", "/wheel/odom"], env, logdir)
    # What a user types to see that the node works (README, ROS quick start): it needs the
    # Python message packages (python3-nav-msgs, ...) that scripts/install-deps.sh installs.
    hz = start("hz_" + tag, ["rostopic", "hz", "/lion_node/odometry"], env, logdir) if rate == 1.0 else None
    if play.wait(timeout=120) != 0:
        raise Failure("rosbag play failed (see %s/play_%s.log)" % (logdir, tag))
    if hz is not None:
        stop(hz, signal.SIGINT, 5.0)
    cpu1, wall1 = cpu_seconds(node_pid), time.time()
    # Let the node drain its buffers (idle flush 0.5 s): wait until it stops using CPU.
    last, still = cpu_seconds(node_pid), 0
    for _ in range(200):
        time.sleep(0.1)
        now = cpu_seconds(node_pid)
        still = still + 1 if now - last < 0.005 else 0
        last = now
        if still >= 10:
            break
    time.sleep(0.3)
    if node.poll() is not None:
        raise Failure("lion_node died during playback (exit %s; see %s/lion_node_%s.log)" % (node.returncode, logdir, tag))
    stop(rec, signal.SIGINT, 15.0)
    cpu_total = cpu_seconds(node_pid) - cpu0
    stop(node, signal.SIGINT, 10.0)

    odom, health, keyframes, rec = [], [], 0, []
    with rosbag.Bag(out_bag) as b:
        for topic, msg, rec_t in b.read_messages():
            if topic == "/lion_node/odometry":
                p = msg.pose.pose.position
                odom.append((msg.header.stamp.to_sec(), (p.x, p.y, p.z), msg.pose.covariance))
                rec.append(rec_t.to_sec())
            elif topic == "/lion_node/health":
                health.append(msg)
            elif topic == "/lion_node/keyframes":
                keyframes = len(msg.poses)

    m = {"rate": rate, "odometry": len(odom), "health": len(health), "keyframes": keyframes,
         "cpu_play": (cpu1 - cpu0) / max(1e-9, wall1 - wall0), "play_wall": wall1 - wall0, "cpu_total": cpu_total}
    if len(odom) < 2:
        raise Failure("rate %g: only %d odometry messages recorded" % (rate, len(odom)))
    stamps = [o[0] for o in odom]
    m["out_of_order"] = sum(1 for a, b in zip(stamps, stamps[1:]) if b <= a)
    m["output_rate"] = (len(stamps) - 1) / (stamps[-1] - stamps[0])
    # Record times are /clock (sim) time: the rate seen by a subscriber, in bag time.
    m["record_rate"] = (len(rec) - 1) / max(1e-9, rec[-1] - rec[0])
    off = {key(t): p for t, p in offline}
    diffs = []
    for t, p, _ in odom:
        q = off.get(key(t))
        if q is not None:
            diffs.append(math.dist(p, q))
    m["matched"] = len(diffs)
    m["offline"] = len(offline)
    m["max_diff"] = max(diffs) if diffs else float("inf")
    m["rms_diff"] = math.sqrt(sum(d * d for d in diffs) / len(diffs)) if diffs else float("inf")
    m["max_step"] = max(math.dist(a[1], b[1]) for a, b in zip(odom, odom[1:]))
    m["cov_set"] = all(c[0] > 0.0 and c[35] > 0.0 for _, _, c in odom)
    m["final_health"] = health_values(health[-1]) if health else {}
    m["levels"] = [max(s.level for s in h.status) for h in health]
    if hz is not None:
        with open(os.path.join(logdir, "hz_" + tag + ".log")) as f:
            text = f.read()
        rates = [float(line.split(":")[1]) for line in text.splitlines() if line.startswith("average rate:")]
        m["rostopic_hz"] = rates[-1] if rates else None
        m["rostopic_hz_text"] = ("average rate %.3f Hz" % rates[-1] if rates else
                                 (text.strip().splitlines()[-1] if text.strip() else "(nothing printed)"))
    return m


def report(m):
    h = m["final_health"]
    log("rate %g: %d odometry msgs (offline %d, matched %d), output rate %.2f Hz by stamp, %.2f Hz by arrival "
        "(sim clock), max step %.4f m, %d health msgs, %d keyframes" % (
            m["rate"], m["odometry"], m["offline"], m["matched"], m["output_rate"], m["record_rate"], m["max_step"],
            m["health"], m["keyframes"]))
    log("rate %g: online vs offline position difference: max %.6f m, RMS %.6f m" % (m["rate"], m["max_diff"],
                                                                                     m["rms_diff"]))
    log("rate %g: node CPU %.1f %% of one core while playing (%.1f s wall), %.2f s CPU in all" % (
        m["rate"], 100 * m["cpu_play"], m["play_wall"], m["cpu_total"]))
    log("rate %g: final health: state=%s kappa=%s imu_rate=%s dropped_overload=%s late=%s dropped_out_of_order=%s "
        "error_events=%s smoother_resets=%s max_queued_seen=%s" % (
            m["rate"], h.get("state"), h.get("kappa"), h.get("imu_rate"), h.get("dropped_overload"), h.get("late"),
            h.get("dropped_out_of_order"), h.get("error_events"), h.get("smoother_resets"), h.get("max_queued_seen")))


CHECKS = []


def check(cond, what, errors):
    log(("  ok    " if cond else "  FAIL  ") + what)
    CHECKS.append(what)
    if not cond:
        errors.append(what)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lion")
    ap.add_argument("--node")
    ap.add_argument("--work", required=True)
    ap.add_argument("--skip", help="skip with this reason (ROS absent at configure time)")
    ap.add_argument("--duration", type=float, default=15.0)
    args = ap.parse_args()
    if args.skip:
        log("SKIPPED: " + args.skip)
        return SKIP
    env = dict(os.environ)
    env["PATH"] = "/usr/bin:/bin:" + env.get("PATH", "")
    missing = [t for t in ("roscore", "rosbag") if shutil.which(t, path=env["PATH"]) is None]
    try:
        import rosbag  # noqa: F401
    except ImportError:
        missing.append("python3-rosbag")
    if missing:
        log("SKIPPED: ROS is not installed (missing: %s); scripts/install-deps.sh installs it" % ", ".join(missing))
        return SKIP

    if os.path.exists(args.work):
        shutil.rmtree(args.work)
    logdir = os.path.join(args.work, "logs")
    os.makedirs(logdir)
    port = free_port()
    env.update({"ROS_MASTER_URI": "http://localhost:%d" % port, "ROS_HOME": os.path.join(args.work, "ros_home"),
                "ROS_LOG_DIR": os.path.join(args.work, "ros_log"), "ROS_HOSTNAME": "localhost"})
    env.pop("ROS_IP", None)

    sim = os.path.join(args.work, "sim")
    t = run_checked([args.lion, "simulate", "--scenario", "arch-coal-mine", "--out", sim, "--duration",
                     str(args.duration), "--seed", "1"], env, "lion simulate", 120)
    bag = os.path.join(sim, "arch-coal-mine.bag")
    config = os.path.join(sim, "calibration.yaml")
    log("simulated %.0f s of arch-coal-mine in %.1f s" % (args.duration, t))
    t = run_checked([args.lion, "run", bag, "--config", config, "--out", os.path.join(args.work, "offline")], env,
                    "lion run", 120)
    offline = read_tum(os.path.join(args.work, "offline", "odometry.tum"))
    log("offline lion run: %d odometry outputs in %.1f s" % (len(offline), t))

    # The launch file resolves pkg="lion" type="lion_node" through the package CMake made.
    lenv = dict(env)
    lenv["ROS_PACKAGE_PATH"] = os.path.join(os.path.dirname(os.path.abspath(args.node)), "..", "ros")
    r = subprocess.run(["roslaunch", "--args", "lion_node", LAUNCH, "config:=" + config], env=lenv,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)
    launch_ok = r.returncode == 0 and "lion_node" in r.stdout
    log("roslaunch --args lion_node launch/lion.launch: " + r.stdout.strip().splitlines()[-1] if r.stdout.strip()
        else "roslaunch printed nothing")

    start("roscore", ["roscore", "-p", str(port)], env, logdir)
    master = xmlrpc.client.ServerProxy(env["ROS_MASTER_URI"])
    wait_for("roscore on port %d" % port, lambda: master.getPid("/test")[0] == 1, 30)
    master.setParam("/test", "/use_sim_time", True)
    log("roscore up on port %d" % port)

    errors = []
    check(launch_ok, "launch/lion.launch resolves the lion_node binary", errors)
    m1 = online_run(1.0, args, env, master, bag, config, logdir, offline)
    report(m1)
    check(abs(m1["output_rate"] - IMU_RATE) <= 0.05 * IMU_RATE, "rate 1: odometry at IMU rate within 5 %", errors)
    check(m1["out_of_order"] == 0, "rate 1: odometry stamps increasing", errors)
    check(m1["matched"] >= 0.99 * len(offline) and m1["matched"] >= 0.99 * m1["odometry"],
          "rate 1: online and offline outputs at the same stamps (>= 99 %)", errors)
    check(m1["max_diff"] < 0.01, "rate 1: online trajectory within 1 cm of offline", errors)
    check(m1["health"] >= 5, "rate 1: ~health published", errors)
    check(m1["cov_set"], "rate 1: odometry carries a pose covariance", errors)
    h1 = m1["final_health"]
    check(h1.get("dropped_overload") == "0" and h1.get("dropped_out_of_order") == "0",
          "rate 1: nothing dropped by the node", errors)
    check(m1["keyframes"] > 0, "rate 1: ~keyframes published", errors)
    log("rate 1: rostopic hz /lion_node/odometry: " + m1["rostopic_hz_text"])
    check(m1["rostopic_hz"] is not None and abs(m1["rostopic_hz"] - IMU_RATE) <= 0.1 * IMU_RATE,
          "rate 1: rostopic hz /lion_node/odometry reports the IMU rate (within 10 %)", errors)

    m3 = online_run(3.0, args, env, master, bag, config, logdir, offline)
    report(m3)
    h3 = m3["final_health"]
    check(h3.get("error_events") == "0" and h3.get("smoother_resets") == "0",
          "rate 3: no ERROR and no smoother reset in ~health", errors)
    check(m3["max_diff"] < 0.5, "rate 3: odometry within 0.5 m of offline", errors)
    check(m3["max_step"] < 0.1, "rate 3: no jump between consecutive outputs (< 0.1 m)", errors)
    check(m3["matched"] >= 0.9 * len(offline), "rate 3: >= 90 % of the offline stamps published", errors)
    check(m3["health"] >= 2, "rate 3: ~health published", errors)

    # The supervisor in the node (~method hero): same output as `lion run --method hero`.
    run_checked([args.lion, "run", bag, "--config", config, "--method", "hero", "--out",
                 os.path.join(args.work, "offline_hero")], env, "lion run --method hero", 120)
    offline_hero = read_tum(os.path.join(args.work, "offline_hero", "odometry.tum"))
    mh = online_run(1.0, args, env, master, bag, config, logdir, offline_hero, "hero")
    report(mh)
    hh = mh["final_health"]
    check(abs(mh["output_rate"] - IMU_RATE) <= 0.05 * IMU_RATE, "hero: odometry at IMU rate within 5 %", errors)
    check(mh["max_diff"] < 0.01, "hero: online supervised trajectory within 1 cm of offline", errors)
    check(hh.get("supervisor") == "on" and hh.get("active_source") in ("lion", "wio"),
          "hero: ~health carries the supervisor and its active source", errors)
    if errors:
        log("ros_node_live: %d of %d checks failed" % (len(errors), len(CHECKS)))
        log("logs: " + logdir)
        return 1
    log("ros_node_live: all checks passed")
    return 0


def on_signal(signum, _frame):
    raise Failure("interrupted by signal %d" % signum)


if __name__ == "__main__":
    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGALRM, on_signal)
    signal.alarm(270)  # below the ctest TIMEOUT: clean up before ctest kills us
    code = 1
    try:
        code = main()
    except Failure as e:
        log("FAIL: %s" % e)
        code = 1
    except Exception as e:  # a missing binary, an unreadable bag, ...: fail clearly, still clean up
        import traceback
        traceback.print_exc()
        log("FAIL: %s: %s" % (type(e).__name__, e))
        code = 1
    finally:
        cleanup()
    sys.exit(code)
