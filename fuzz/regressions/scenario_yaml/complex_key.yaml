%name: corrid 
? grid: |
  :
  beaøs: 90
start: [0, 0]
