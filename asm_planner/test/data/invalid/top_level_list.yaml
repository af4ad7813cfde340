# The top level is a sequence.
- name: minimal
- structure: {}
