map: 4x4
trials: 5
agents: fixed,volitional
volitional: {factor: 0.9, trigger: drop}
event: auto
metrics: {mi_window: 10, sampen: {m: 2, r: 0.2}}
