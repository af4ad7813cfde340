# The crane refuses the next brace (BRACE_FAILED once; the retry succeeds).
faults:
  - {type: BRACE_FAILURE, next: brace}
