"""Loads the policy.pt written by test_policy_export with Python's torch.jit.load and compares
its actions on the same observations with the C++ policy's (expected.txt), to 1e-6."""
import os
import sys


def read_tensor(torch, path):
    with open(path) as f:
        shape = [int(v) for v in f.readline().split()]
        values = [float(line) for line in f if line.strip()]
    return torch.tensor(values, dtype=torch.float32).reshape(shape)


def main():
    try:
        import torch
    except ImportError:
        print("SKIP: this python has no torch (use /usr/bin/python3 with python3-torch)")
        return 77
    d = sys.argv[1]
    policy = torch.jit.load(os.path.join(d, "policy.pt"))
    obs = read_tensor(torch, os.path.join(d, "obs.txt"))
    expected = read_tensor(torch, os.path.join(d, "expected.txt"))
    with torch.no_grad():
        got = policy(obs)
    if got.shape != expected.shape:
        print(f"FAIL: shape {tuple(got.shape)} != {tuple(expected.shape)}")
        return 1
    # expected.txt holds 9 significant digits; allow 1e-6 of the action scale.
    tol = 1e-6 * max(1.0, float(expected.abs().max()))
    err = float((got - expected).abs().max())
    print(f"max |python - C++| = {err:.3g} (tolerance {tol:.3g}); obs_shape {list(policy.obs_shape)}")
    return 0 if err <= tol else 1


if __name__ == "__main__":
    sys.exit(main())
