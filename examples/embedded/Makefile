# examples/embedded/Makefile: generates the paper's gain schedulers K_P, K_I, K_D with
# `fuzzy codegen` and builds the F-PID channel of fpid.h / fpid_q15.h (README.md):
#   make              the host demos (double, float, q15) in build/
#   make run          runs them
#   make arm          the static libraries for arm-none-eabi: Cortex-M4F (float, double) and
#                     Cortex-M0 (q15), with their sizes (arm-none-eabi-size) and stack (.su files)
# FUZZY is the fuzzy CLI of a build of this repository (scripts/setup.sh builds build/apps/fuzzy).
ROOT     ?= ../..
FUZZY    ?= $(ROOT)/build/apps/fuzzy
RULES    ?= $(ROOT)/rules/paper
OUT      ?= build
CC       ?= cc
ARM_CC   ?= arm-none-eabi-gcc
ARM_AR   ?= arm-none-eabi-ar
ARM_SIZE ?= arm-none-eabi-size
STRICT   := -std=c99 -pedantic -Wall -Wextra -Wconversion -Werror -ffp-contract=off
M4F      := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -Os
M0       := -mcpu=cortex-m0 -mthumb -Os
ENGINES  := kp ki kd

.PHONY: all run arm clean
all: $(OUT)/demo $(OUT)/demo_float $(OUT)/demo_q15

# $(OUT)/gen/SCALAR/NAME.{h,c} from rules/paper/NAME.ini
define generate
$(OUT)/gen/$(1)/$(2).c: $(RULES)/$(2).ini $(RULES)/$(2).rules
	@mkdir -p $(OUT)/gen/$(1)
	$(FUZZY) codegen $(RULES)/$(2).ini --out $(OUT)/gen/$(1) --scalar $(1)
$(OUT)/gen/$(1)/$(2).h: $(OUT)/gen/$(1)/$(2).c ;
endef
$(foreach s,double float q15,$(foreach e,$(ENGINES),$(eval $(call generate,$(s),$(e)))))
gen = $(foreach e,$(ENGINES),$(OUT)/gen/$(1)/$(e).c $(OUT)/gen/$(1)/$(e).h)
gen_c = $(foreach e,$(ENGINES),$(OUT)/gen/$(1)/$(e).c)

$(OUT)/demo: demo.c fpid.c fpid.h $(call gen,double)
	$(CC) $(STRICT) -O2 -I. -I$(OUT)/gen/double -o $@ demo.c fpid.c $(call gen_c,double) -lm
$(OUT)/demo_float: demo.c fpid.c fpid.h $(call gen,float)
	$(CC) $(STRICT) -O2 -DFPID_FLOAT -I. -I$(OUT)/gen/float -o $@ demo.c fpid.c $(call gen_c,float) -lm
$(OUT)/demo_q15: demo_q15.c fpid_q15.c fpid_q15.h $(call gen,q15)
	$(CC) $(STRICT) -O2 -I. -I$(OUT)/gen/q15 -o $@ demo_q15.c fpid_q15.c $(call gen_c,q15)

run: all
	$(OUT)/demo
	$(OUT)/demo_float
	$(OUT)/demo_q15

# $(OUT)/TARGET/libfpid.a: the channel and its schedulers, compiled with -fstack-usage.
# $(1) target, $(2) scalar, $(3) flags, $(4) channel source
define library
$(OUT)/$(1)/libfpid.a: $(4) $(call gen,$(2))
	@mkdir -p $(OUT)/$(1)
	cd $(OUT)/$(1) && $(ARM_CC) $(STRICT) $(3) -fstack-usage -I$(CURDIR) -I$(CURDIR)/$(OUT)/gen/$(2) -c \
	  $(addprefix $(CURDIR)/,$(4) $(call gen_c,$(2)))
	$(ARM_AR) rcs $$@ $$(addprefix $(OUT)/$(1)/,$$(notdir $$(patsubst %.c,%.o,$(4) $(call gen_c,$(2)))))
endef
$(eval $(call library,m4f-float,float,$(M4F) -DFPID_FLOAT,fpid.c))
$(eval $(call library,m4f-double,double,$(M4F),fpid.c))
$(eval $(call library,m0-q15,q15,$(M0),fpid_q15.c))

arm: $(OUT)/m4f-float/libfpid.a $(OUT)/m4f-double/libfpid.a $(OUT)/m0-q15/libfpid.a
	$(ARM_SIZE) -t $^
	cat $(OUT)/m4f-float/*.su $(OUT)/m4f-double/*.su $(OUT)/m0-q15/*.su

clean:
	rm -rf $(OUT)
