seed: 3
episodes: 50
controllers: planner,learner:vdbe,hybrid
rewards: {goal: 1.0, hazard: -1.0, step: -0.01}
planner: {time_limit: 0.5, iterations: 1000}
volitional: {spike: 0.9, trigger: om-event}
