"""The model and its code generation: the validated settings (params), the symbolic
equations (model), CasADi to C (codegen, used by build_codegen.py) and the loading of the
compiled functions (native)."""
