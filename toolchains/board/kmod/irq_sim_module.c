// SPDX-License-Identifier: GPL-2.0
// kernel/irq/irq_sim.c as a module: the kernel tree builds it in (a bool
// option, CONFIG_IRQ_SIM) and Debian's arm64 kernel does not, yet gpio-sim
// needs it. prepare.sh copies the file as irq_sim_impl.c, patched for a module.
#include <linux/module.h>
#include "irq_sim_impl.c"
MODULE_LICENSE("GPL");
MODULE_DESCRIPTION("Interrupt simulator, kernel/irq/irq_sim.c built as a module for the facet board");
