"""The paper's three agents (fixed, random and volitional epsilon) as a Python
Q-learner on FrozenLake with its Om event (state 9 becomes a hole), on
volohm.FrozenLakeEnv or, with --gymnasium, on Gymnasium's own FrozenLake-v1.
volohm's lake follows Gymnasium's random stream, so both print the same.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/three_agents.py
"""

import argparse

import numpy as np

import volohm

# The released script's settings (its first-index ties would leave the
# learner at the start: with all values 0, argmax is LEFT, into the wall).
ALPHA, GAMMA, EVENT = 0.5, 0.99, 9


def lake(use_gymnasium, desc, slippery, np_random=None):
    if not use_gymnasium:
        return volohm.FrozenLakeEnv(desc=desc, is_slippery=slippery)
    import gymnasium

    env = gymnasium.make("FrozenLake-v1", desc=desc, is_slippery=slippery)
    if np_random is not None:
        env.unwrapped.np_random = np_random  # the stream goes on
    return env


def episodes_to_converge(env, rule, q, rng, cap, options=None):
    returns = []
    while len(returns) < cap and not (len(returns) >= 5 and np.mean(returns[-5:]) >= 0.8):
        epsilon, alpha = rule.begin_episode(ALPHA)
        state, _ = env.reset(options=options)
        options, done, total = None, False, 0.0
        while not done:
            best = np.flatnonzero(q[state] == q[state].max())  # ties: at random
            explore = rng.random() < epsilon
            action = int(rng.integers(4) if explore else rng.choice(best))
            nxt, reward, terminated, truncated, _ = env.step(action)
            target = reward + (0 if terminated else GAMMA * q[nxt].max())
            q[state, action] += alpha * (target - q[state, action])
            state, done, total = nxt, terminated or truncated, total + reward
        rule.on_episode_end(total)
        returns.append(total)
    return len(returns)


def trial(agent, seed, use_gymnasium, slippery):
    rule = volohm.ExplorationRule(agent, n_states=16, seed=seed)
    q, rng = np.zeros((16, 4)), np.random.default_rng(seed)
    env = lake(use_gymnasium, volohm.MAPS["4x4"], slippery)
    env.reset(seed=seed)
    episodes_to_converge(env, rule, q, rng, cap=500)
    rule.on_mastery()
    rule.on_om_event([EVENT])
    desc = [list(row) for row in volohm.MAPS["4x4"]]
    desc[EVENT // 4][EVENT % 4] = "H"
    if use_gymnasium:
        env = lake(True, ["".join(row) for row in desc], slippery, env.unwrapped.np_random)
        return episodes_to_converge(env, rule, q, rng, cap=1000)
    return episodes_to_converge(env, rule, q, rng, cap=1000, options={"om_event": [EVENT]})


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--trials", type=int, default=50)
    parser.add_argument("--gymnasium", action="store_true")
    parser.add_argument("--slippery", action="store_true", help="the slippery lake")
    args = parser.parse_args()
    for agent in ("fixed", "random", "volitional"):
        n = np.array([trial(agent, seed, args.gymnasium, args.slippery)
                      for seed in range(args.trials)])
        print(f"{agent:10s} episodes to converge after the event: mean {n.mean():.2f}, "
              f"SD {n.std():.2f}, median {np.median(n):.0f} ({args.trials} trials)")


if __name__ == "__main__":
    main()
