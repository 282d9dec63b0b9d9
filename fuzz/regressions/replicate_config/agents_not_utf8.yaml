map: 4x4
trials: 5
agents: fixeioœÓ‰“–‹šonal
volitional: {factor: 0.9, trigger: drop}
event: auto
metric9, trigger: drop}
event: auto
m2, r: 0.2}}
