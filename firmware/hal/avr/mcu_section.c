// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// Tags the ELF with its MCU and clock for simavr (the .mmcu section is not
// loaded into flash). C, not C++: avr_mcu_section.h does not compile as C++.
// Both boards' images use it: avr-gcc defines the part's macro from -mmcu.
#include <avr/io.h>

#include "avr_mcu_section.h"

#if defined(__AVR_ATmega644P__)
AVR_MCU(F_CPU, "atmega644p");
#else
AVR_MCU(F_CPU, "atmega32");
#endif
