# strahl.mk - render strahl and POV-Ray scenes from your own Makefile.
#
#   include /usr/local/share/strahl/strahl.mk
#   all: picture.png other.exr
#
# picture.png is made from picture.pov or picture.scene (also .exr .tga
# .ppm .hdr .bmp .jpg, the format by the extension) and is re-rendered when
# the scene or any file it #includes changes (strahl writes picture.png.d
# with -MD).  Including this file never changes your default goal.
# Set STRAHL (the program) and STRAHL_FLAGS (options) as you like.
#
# For scenes in one folder and pictures in another:
#   $(eval $(call strahl_rule,OUTDIR,SCENEDIR))
# An animation's frames as separate targets (make -j4 renders four at once):
#   $(eval $(call strahl_animation,STEM,FRAMES,SCENE[,FLAGS]))
#   all: $(STEM_FRAMES)
# makes STEM01.png .. STEMnn.png (POV-Ray's names: as many digits as FRAMES
# has) from SCENE (a .pov or .scene file, or an .ini file naming it) with
# +KFI1 +KFF<FRAMES>, one frame per target.

STRAHL ?= strahl
STRAHL_FLAGS ?=
STRAHL_DEP ?=
STRAHL_EXTS := png exr tga ppm hdr bmp jpg

# the .d files define targets: keep whatever default goal came before
strahl_saved_goal := $(.DEFAULT_GOAL)

define strahl_ext_rules
%.$(1): %.pov $$(STRAHL_DEP)
	$$(STRAHL) render $$(STRAHL_FLAGS) -MD -MF $$@.d -o $$@ $$<
%.$(1): %.scene $$(STRAHL_DEP)
	$$(STRAHL) render $$(STRAHL_FLAGS) -MD -MF $$@.d -o $$@ $$<
endef
$(foreach e,$(STRAHL_EXTS),$(eval $(call strahl_ext_rules,$(e))))

-include $(wildcard $(foreach e,$(STRAHL_EXTS),*.$(e).d))

define strahl_dir_rules
$(1)/%.$(3): $(2)/%.pov $$(STRAHL_DEP)
	@mkdir -p $$(@D)
	$$(STRAHL) render $$(STRAHL_FLAGS) -MD -MF $$@.d -o $$@ $$<
$(1)/%.$(3): $(2)/%.scene $$(STRAHL_DEP)
	@mkdir -p $$(@D)
	$$(STRAHL) render $$(STRAHL_FLAGS) -MD -MF $$@.d -o $$@ $$<
endef

define strahl_rule
strahl_saved_goal := $$(.DEFAULT_GOAL)
$$(foreach e,$$(STRAHL_EXTS),$$(eval $$(call strahl_dir_rules,$(1),$(2),$$(e))))
-include $$(wildcard $$(foreach e,$$(STRAHL_EXTS),$(1)/*.$$(e).d))
.DEFAULT_GOAL := $$(strahl_saved_goal)
endef

define strahl_animation
$(1)_FRAMES := $$(addprefix $(1),$$(addsuffix .png,$$(shell seq -w 1 $(2))))
strahl_saved_goal := $$(.DEFAULT_GOAL)
$$($(1)_FRAMES): $(1)%.png: $(3) $$(STRAHL_DEP)
	$$(STRAHL) render $$(STRAHL_FLAGS) $(4) $(3) +KFI1 +KFF$(2) +SF$$* +EF$$* -MD -MF $$@.d +O$(1)
-include $$(wildcard $$(addsuffix .d,$$($(1)_FRAMES)))
.DEFAULT_GOAL := $$(strahl_saved_goal)
endef

.DEFAULT_GOAL := $(strahl_saved_goal)
