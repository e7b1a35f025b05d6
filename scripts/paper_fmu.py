"""The main job: run the paper's scenarios through ShiftRobot.fmu with fmpy, print the table of
docs/model.md section 8 and the limit-block sweep of Fig. 11, and write the figures.

Usage: python scripts/paper_fmu.py [--fmu target/fmu/ShiftRobot.fmu] [--out out]
"""

import argparse
import math
import pathlib

import checks
import fmpy
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEG = math.pi / 180
GEARS = ["P", "R", "N", "D", "S"]
PROCESSES = [("PR", 90.0), ("RN", 82.0), ("ND", 76.3), ("DS", 70.4)]
OUT = ["phi1", "gear", "target_gear", "settled", "gear_skip", "settle_time", "limit_hits", "lock_hits"]


def joint_angle_for_lever(q, phi0, l1=0.367, H=0.6779):
    x_lock = H / math.tan(phi0)
    phi2 = math.atan2(H - l1 * math.sin(q), x_lock - l1 * math.cos(q))
    return phi2 - q + math.pi


def run(fmu, unzipped, stop=1.5, **start):
    return fmpy.simulate_fmu(unzipped, model_description=fmu, start_values=start, stop_time=stop,
                             output_interval=1e-3, output=OUT)


def cell(r):
    last = r[-1]
    return "{:>4}  {:>9.3f}  {:>9.4f}  {:>4} {:>5}  {:<4}".format(
        GEARS[last["gear"]], last["phi1"] / DEG, last["settle_time"], last["lock_hits"], last["limit_hits"],
        "SKIP" if last["gear_skip"] else "-")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--fmu", default="target/fmu/ShiftRobot.fmu")
    ap.add_argument("--out", default="out")
    args = ap.parse_args()
    checks.refuse_unusable(ap, args, fmu=("FMU", "target/fmu/ShiftRobot.fmu"), out="directory")
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    md = fmpy.read_model_description(args.fmu)
    unzipped = fmpy.extract(args.fmu)

    print(f"ShiftRobot.fmu (GUID {md.guid}) through fmpy {fmpy.__version__}, Co-Simulation, 1 ms steps")
    print("Shifting processes (docs/model.md section 8): final gear, final angle (deg), settle time (s), "
          "impacts on self-lock / limit block, gear-skip")
    h = "{:>4}  {:>9}  {:>9}  {:>4} {:>5}  {:<4}".format("gear", "final", "settle", "lock", "limit", "skip")
    print("{:<8} {:>6} | {:^43} | {:^43}".format("process", "phi0", "with robot", "without robot (Eq. 11)"))
    print("{:<8} {:>6} | {:<43} | {:<43}".format("", "deg", h, h))
    results = {}
    for name, phi0 in PROCESSES:
        for robot in (True, False):
            results[(name, robot)] = run(md, unzipped, phi0=phi0 * DEG, robot_attached=robot)
        print("{:<8} {:>6.1f} | {:<43} | {:<43}".format(name, phi0, cell(results[(name, True)]),
                                                       cell(results[(name, False)])))

    for robot, fname, title in [(True, "fig8_lever_angle_with_robot.png", "Robot attached (Fig. 8)"),
                                (False, "fig10_lever_angle_without_robot.png", "Lever alone, Eq. 11 (Fig. 10)")]:
        fig, axes = plt.subplots(2, 2, figsize=(11, 8))
        for ax, (name, phi0) in zip(axes.flat, PROCESSES):
            r = results[(name, robot)]
            ax.plot(r["time"], r["phi1"] / DEG)
            ax.set_title(f"{name} (phi0 = {phi0} deg)")
            ax.set_xlabel("time (s)")
            ax.set_ylabel("lever angle (deg)")
            ax.grid(True, alpha=0.3)
        fig.suptitle(f"Lever angle in the four passive processes through the FMU: {title}")
        fig.tight_layout()
        fig.savefig(out / fname, dpi=110)
        plt.close(fig)

    print()
    print("ND with the limit block (Fig. 11): lever angle of the block (deg), impacts on it, "
          "secondary collision, settle time (s), final gear")
    sweep = [71.0, 71.25, 71.5, 71.75, 72.0, 72.25, 72.5]
    fig, ax = plt.subplots(figsize=(11, 7))
    best = None
    for q in sweep:
        theta = joint_angle_for_lever(q * DEG, 76.3 * DEG)
        r = run(md, unzipped, stop=1.0, phi0=76.3 * DEG, limit_block_enabled=True, limit_block_joint_angle=theta)
        last = r[-1]
        secondary = last["limit_hits"] > 1
        ok = last["limit_hits"] >= 1 and not secondary and last["settled"] and not last["gear_skip"]
        if ok and (best is None or q > best):
            best = q
        print("{:>8.3f} {:>7} {:>9} {:>9.4f} {:>5}".format(q, last["limit_hits"], "yes" if secondary else "no",
                                                          last["settle_time"], GEARS[last["gear"]]))
        line, = ax.plot(r["time"], r["phi1"] / DEG, label=f"block at {q:.2f} deg")
        hits = [i for i in range(1, len(r)) if r["limit_hits"][i] > r["limit_hits"][i - 1]]
        ax.plot(r["time"][hits], r["phi1"][hits] / DEG, "o", mfc="none", color=line.get_color(), ms=8)
        st = [i for i in range(len(r)) if r["settled"][i]]
        if st:
            ax.plot(r["time"][st[0]], r["phi1"][st[0]] / DEG, "s", color=line.get_color(), ms=8)
    print(f"best position (closest to D without secondary collision): lever {best:.3f} deg"
          if best is not None else "no position is hit once and settles in D")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("lever angle (deg)")
    ax.set_title("ND with the limit block through the FMU (Fig. 11): circles impacts, squares settled")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "fig11_limit_block_sweep.png", dpi=110)
    plt.close(fig)
    print(f"\nfigures in {out}/")


if __name__ == "__main__":
    main()
