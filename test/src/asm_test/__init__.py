"""asm_test: end-to-end harness of the asm stack (run monitor, goal check, pictures, campaign)."""
