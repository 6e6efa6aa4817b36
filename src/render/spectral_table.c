/* spectral_table.c - POV-Ray's table of spectral hues, as data.
 *
 * Origin: POV-Ray 3.7.0.10, source/backend/colour/spectral.cpp, the array
 * SpectralHueIntegral[74] of the variant that file compiles (its "variant
 * 3"): for each wavelength from 375 nm to 740 nm in steps of 5 nm, the
 * integral of a linear-RGB hue over the spectrum up to that wavelength,
 * each channel reaching 1 at the red end.  render/dispersion.c reads a
 * spectral band's colour from it (the difference of the integral across
 * the band).  POV-Ray is Copyright 1991-2013 Persistence of Vision
 * Raytracer Pty. Ltd. and licensed under the GNU Affero General Public
 * License version 3 (AGPL-3.0); these numbers are carried over unchanged
 * so that strahl's dispersion matches POV-Ray's pictures, and strahl as a
 * whole is therefore distributed under AGPL-3.0-or-later (see LICENSE). */
#include "render/dispersion.h"

const float disp_hue_integral[DISP_HUE_N][3] = {
	{ 0.0000f, 0.0000f, 0.0000f }, /* 375 nm */
	{ 0.0009f, 0.0000f, 0.0038f }, /* 380 nm */
	{ 0.0029f, 0.0000f, 0.0113f }, /* 385 nm */
	{ 0.0058f, 0.0000f, 0.0222f }, /* 390 nm */
	{ 0.0094f, 0.0000f, 0.0363f }, /* 395 nm */
	{ 0.0135f, 0.0000f, 0.0534f }, /* 400 nm */
	{ 0.0178f, 0.0000f, 0.0734f }, /* 405 nm */
	{ 0.0223f, 0.0000f, 0.0960f }, /* 410 nm */
	{ 0.0267f, 0.0000f, 0.1210f }, /* 415 nm */
	{ 0.0308f, 0.0000f, 0.1482f }, /* 420 nm */
	{ 0.0344f, 0.0000f, 0.1775f }, /* 425 nm */
	{ 0.0374f, 0.0000f, 0.2085f }, /* 430 nm */
	{ 0.0394f, 0.0000f, 0.2412f }, /* 435 nm */
	{ 0.0404f, 0.0000f, 0.2753f }, /* 440 nm */
	{ 0.0404f, 0.0000f, 0.3106f }, /* 445 nm */
	{ 0.0404f, 0.0000f, 0.3470f }, /* 450 nm */
	{ 0.0404f, 0.0000f, 0.3841f }, /* 455 nm */
	{ 0.0404f, 0.0000f, 0.4219f }, /* 460 nm */
	{ 0.0404f, 0.0000f, 0.4600f }, /* 465 nm */
	{ 0.0404f, 0.0000f, 0.4984f }, /* 470 nm */
	{ 0.0404f, 0.0000f, 0.5368f }, /* 475 nm */
	{ 0.0404f, 0.0000f, 0.5750f }, /* 480 nm */
	{ 0.0404f, 0.0000f, 0.6128f }, /* 485 nm */
	{ 0.0404f, 0.0000f, 0.6500f }, /* 490 nm */
	{ 0.0404f, 0.0000f, 0.6864f }, /* 495 nm */
	{ 0.0404f, 0.0045f, 0.7218f }, /* 500 nm */
	{ 0.0404f, 0.0131f, 0.7560f }, /* 505 nm */
	{ 0.0404f, 0.0256f, 0.7888f }, /* 510 nm */
	{ 0.0404f, 0.0417f, 0.8200f }, /* 515 nm */
	{ 0.0404f, 0.0612f, 0.8494f }, /* 520 nm */
	{ 0.0404f, 0.0839f, 0.8768f }, /* 525 nm */
	{ 0.0404f, 0.1095f, 0.9020f }, /* 530 nm */
	{ 0.0404f, 0.1378f, 0.9248f }, /* 535 nm */
	{ 0.0404f, 0.1684f, 0.9449f }, /* 540 nm */
	{ 0.0404f, 0.2013f, 0.9623f }, /* 545 nm */
	{ 0.0404f, 0.2360f, 0.9767f }, /* 550 nm */
	{ 0.0404f, 0.2724f, 0.9878f }, /* 555 nm */
	{ 0.0404f, 0.3102f, 0.9956f }, /* 560 nm */
	{ 0.0404f, 0.3492f, 0.9997f }, /* 565 nm */
	{ 0.0404f, 0.3891f, 1.0000f }, /* 570 nm */
	{ 0.0429f, 0.4297f, 1.0000f }, /* 575 nm */
	{ 0.0502f, 0.4707f, 1.0000f }, /* 580 nm */
	{ 0.0620f, 0.5119f, 1.0000f }, /* 585 nm */
	{ 0.0780f, 0.5530f, 1.0000f }, /* 590 nm */
	{ 0.0979f, 0.5937f, 1.0000f }, /* 595 nm */
	{ 0.1215f, 0.6340f, 1.0000f }, /* 600 nm */
	{ 0.1483f, 0.6733f, 1.0000f }, /* 605 nm */
	{ 0.1781f, 0.7117f, 1.0000f }, /* 610 nm */
	{ 0.2105f, 0.7487f, 1.0000f }, /* 615 nm */
	{ 0.2454f, 0.7841f, 1.0000f }, /* 620 nm */
	{ 0.2823f, 0.8178f, 1.0000f }, /* 625 nm */
	{ 0.3210f, 0.8494f, 1.0000f }, /* 630 nm */
	{ 0.3611f, 0.8786f, 1.0000f }, /* 635 nm */
	{ 0.4024f, 0.9054f, 1.0000f }, /* 640 nm */
	{ 0.4446f, 0.9293f, 1.0000f }, /* 645 nm */
	{ 0.4873f, 0.9501f, 1.0000f }, /* 650 nm */
	{ 0.5302f, 0.9677f, 1.0000f }, /* 655 nm */
	{ 0.5731f, 0.9817f, 1.0000f }, /* 660 nm */
	{ 0.6155f, 0.9919f, 1.0000f }, /* 665 nm */
	{ 0.6573f, 0.9981f, 1.0000f }, /* 670 nm */
	{ 0.6982f, 1.0000f, 1.0000f }, /* 675 nm */
	{ 0.7377f, 1.0000f, 1.0000f }, /* 680 nm */
	{ 0.7756f, 1.0000f, 1.0000f }, /* 685 nm */
	{ 0.8116f, 1.0000f, 1.0000f }, /* 690 nm */
	{ 0.8454f, 1.0000f, 1.0000f }, /* 695 nm */
	{ 0.8767f, 1.0000f, 1.0000f }, /* 700 nm */
	{ 0.9052f, 1.0000f, 1.0000f }, /* 705 nm */
	{ 0.9306f, 1.0000f, 1.0000f }, /* 710 nm */
	{ 0.9525f, 1.0000f, 1.0000f }, /* 715 nm */
	{ 0.9707f, 1.0000f, 1.0000f }, /* 720 nm */
	{ 0.9849f, 1.0000f, 1.0000f }, /* 725 nm */
	{ 0.9947f, 1.0000f, 1.0000f }, /* 730 nm */
	{ 0.9998f, 1.0000f, 1.0000f }, /* 735 nm */
	{ 1.0000f, 1.0000f, 1.0000f }, /* 740 nm */
};
