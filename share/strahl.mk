# strahl.mk - render strahl scenes from your own Makefile.
#
#   include /usr/local/share/strahl/strahl.mk
#   all: picture.png
#
# picture.png is made from picture.scene and is re-rendered when the scene
# or any file it #includes changes (strahl writes picture.png.d with -MD).
# Set STRAHL (the program) and STRAHL_FLAGS (options) as you like.
# For scenes in one folder and pictures in another:
#   $(eval $(call strahl_rule,OUTDIR,SCENEDIR))

STRAHL ?= strahl
STRAHL_FLAGS ?=
STRAHL_DEP ?=

%.png: %.scene $(STRAHL_DEP)
	$(STRAHL) render $(STRAHL_FLAGS) -MD -MF $@.d -o $@ $<

-include $(wildcard *.png.d)

define strahl_rule
$(1)/%.png: $(2)/%.scene $$(STRAHL_DEP)
	@mkdir -p $$(@D)
	$$(STRAHL) render $$(STRAHL_FLAGS) -MD -MF $$@.d -o $$@ $$<
-include $$(wildcard $(1)/*.png.d)
endef
