"""A random-action loop of the Gymnasium-style environment (docs/python.md):
the navigator's acceleration drawn uniformly in [-1, 1]^3 (normalised to its
caps) every step, until the episode ends.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/random_env.py [SCENARIO] [--frame out.png]
"""

import argparse
import pathlib

from skyherd.env import HerdingEnv

HERE = pathlib.Path(__file__).resolve().parent
DEFAULT = HERE.parents[1] / "scenarios" / "paper_dispersed.yaml"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario", nargs="?", default=str(DEFAULT))
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--duration", type=float, default=30.0, help="episode length [s]")
    ap.add_argument("--frame", help="save the last frame here (PPM, via render())")
    args = ap.parse_args()

    env = HerdingEnv(args.scenario, overrides={"duration": args.duration},
                     render_mode="rgb_array" if args.frame else None, render_size=(320, 240))
    obs, info = env.reset(seed=args.seed)
    env.action_space.seed(args.seed)
    total, steps = 0.0, 0
    terminated = truncated = False
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        total += reward
        steps += 1
    print(f"{steps} steps, return {total:.3f}, sheep in the goal {info['sheep_in_goal']}, "
          f"terminated {terminated}, truncated {truncated}")
    if args.frame:
        frame = env.render()  # (H, W, 3) uint8
        h, w, _ = frame.shape
        with open(args.frame, "wb") as f:
            f.write(f"P6 {w} {h} 255\n".encode() + frame.tobytes())
        print(f"frame {w}x{h} written to {args.frame}")
    env.close()


if __name__ == "__main__":
    main()
