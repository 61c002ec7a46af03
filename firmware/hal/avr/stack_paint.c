// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// Paints the RAM between the end of .bss (_end) and the top of the stack (__stack) with 0xC5 before anything
// runs, so that whatever is still 0xC5 after a run was never touched: the stack's high-water mark, read back
// through simavr's memory by the virtual crawler (or through a debugger on the real robot). The avr-libc
// manual's "Memory Sections" describes .init1: it runs before .init2 sets up the stack pointer and r1, so this
// is assembly that uses neither (r24, r25 and Z are free at that point).
#include <avr/io.h>

void crawler_paint_stack(void) __attribute__((naked, used, section(".init1")));

void crawler_paint_stack(void) {
    __asm__ volatile(
        "    ldi r30, lo8(_end)\n"
        "    ldi r31, hi8(_end)\n"
        "    ldi r24, 0xC5\n"
        "    ldi r25, hi8(__stack)\n"
        "    rjmp 2f\n"
        "1:  st Z+, r24\n"
        "2:  cpi r30, lo8(__stack)\n"
        "    cpc r31, r25\n"
        "    brlo 1b\n"
        "    breq 1b\n" ::);
}
