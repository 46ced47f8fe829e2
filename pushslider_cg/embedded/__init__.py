"""The Family-of-Modes controller as generated C: emit and compile it (controller_codegen), its C
sources (csrc/), and the ctypes runtime that loads and calls it (ccontroller)."""
