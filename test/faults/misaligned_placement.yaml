# The next install is put 8 cm off: MISALIGNED, the component MISPLACED (repair or re-plan).
faults:
  - {type: MISALIGNED_PLACEMENT, next: manipulate, params: {dx: 0.08}}
