// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// Tags the ELF with its MCU and clock for simavr (the .mmcu section is not
// loaded into flash). C, not C++: avr_mcu_section.h does not compile as C++.
#include <avr/io.h>

#include "avr_mcu_section.h"

AVR_MCU(F_CPU, "atmega32");
