# The generated pusher-slider functions in a plain C program.
#
#   make                 builds ./embed_demo (and ./embed_threads, the pthreads check)
#   make run             builds and runs the demo
#   make GEN=/path/to/generated   when the generated folder lives elsewhere
#
# The only files needed from the repository are generated/pscg.h, generated/pscg_model.h
# and generated/pscg_model.c; the only library is libm.  The warning flags are not
# optional: the generated code compiles cleanly under them.

GEN ?= ../../generated
CC ?= cc
CFLAGS ?= -O2 -g
STRICT := -std=c99 -Wall -Wextra -Werror
MODEL := $(GEN)/pscg_model.c
HEADERS := $(GEN)/pscg.h $(GEN)/pscg_model.h

all: embed_demo embed_threads

embed_demo: embed_demo.c $(MODEL) $(HEADERS)
	$(CC) $(STRICT) $(CFLAGS) -I$(GEN) embed_demo.c $(MODEL) -o $@ -lm

embed_threads: embed_threads.c $(MODEL) $(HEADERS)
	$(CC) $(STRICT) $(CFLAGS) -pthread -I$(GEN) embed_threads.c $(MODEL) -o $@ -lm

run: embed_demo
	./embed_demo

# A program linked against the C Family-of-Modes controller library (docs/embedding.md):
#   make ctrl_demo D="$(python -m pushslider_cg.build --path controller)" && ./ctrl_demo
ctrl_demo: ctrl_demo.c
	@test -n "$(D)" || { echo 'set D to the controller folder: D="$$(python -m pushslider_cg.build --path controller)"'; exit 2; }
	$(CC) $(STRICT) $(CFLAGS) -I$(D) ctrl_demo.c -L$(D) -lpscg_fom -Wl,-rpath,$(D) -pthread -o $@ -lm

clean:
	rm -f embed_demo embed_threads ctrl_demo

.PHONY: all run clean
