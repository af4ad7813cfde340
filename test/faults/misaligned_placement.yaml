# The next install is put 8 cm off: MISALIGNED, the component MISPLACED (grasped again where it lies and installed once more: level 1).
faults:
  - {type: MISALIGNED_PLACEMENT, next: manipulate, params: {dx: 0.08}}
