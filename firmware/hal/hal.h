// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The firmware's only view of the hardware (QMK's platforms/timer.h idea):
// a tiny C API. firmware/hal/avr/ implements it with the ATmega32's registers
// and ISRs, firmware/hal/avr_lab/ with the laboratory board's ATmega644P (and
// its servo bus, hal/servo_bus.h); firmware/hal/fake/ with variables that host
// tests set. Nothing above this seam knows a register name, so the robot's
// logic compiles unchanged for the host and is tested there.
#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** The prototype's two servos: OC1A drives the arm joint (grid rows), OC1B the hand joint (grid columns). */
enum { HAL_SERVO_ARM = 0, HAL_SERVO_HAND = 1 };

/** Servo pulse limits in microseconds (standard hobby servos; 1.5 ms is the centre). */
enum { HAL_SERVO_MIN_US = 1000, HAL_SERVO_MAX_US = 2000 };

/** DIP switch bits as returned by hal_dip_switches(); a set bit is a switch turned on. */
enum {
    HAL_DIP_INVERT_ENCODER = 0x01,  ///< switch 1: reward = -encoder ticks, the robot learns to walk backwards
    HAL_DIP_AUTOSTART = 0x02,       ///< switch 2: start walking at power-up (no PC needed)
    HAL_DIP_RESET_LEARNING = 0x04,  ///< switch 3: ignore the tables saved in the EEPROM at power-up
};

/** Size of the EEPROM (ATmega32: 1024 bytes; the lab board's ATmega644P: 2048). */
#if defined(CRAWLER_LAB_BOARD) && CRAWLER_LAB_BOARD
enum { HAL_EEPROM_SIZE = 2048 };
#else
enum { HAL_EEPROM_SIZE = 1024 };
#endif

/** Sets up timers, servo PWM, encoder interrupt, UART and switches, then enables interrupts. */
void hal_init(void);

/** Milliseconds since hal_init(), wrapping after 49 days. */
uint32_t hal_millis(void);

/** Commands a servo pulse width (clamped to HAL_SERVO_MIN_US..HAL_SERVO_MAX_US); the prototype board. */
void hal_servo_set(uint8_t servo, uint16_t pulse_us);

/** The encoder's signed tick count since hal_init(): up when the wheel turns forward. */
int32_t hal_encoder_count(void);

/** The DIP switches (HAL_DIP_* bits), read now. */
uint8_t hal_dip_switches(void);

/** Takes one received byte; false when the receive buffer is empty. */
bool hal_uart_read(uint8_t* byte);

/** Queues one byte for sending; false when the transmit buffer is full (try again later). */
bool hal_uart_write(uint8_t byte);

/** Bytes the receive ring lost because it was full (for the link statistics). */
uint16_t hal_uart_overruns(void);

void hal_eeprom_read(uint16_t address, void* data, uint16_t length);
/** Writes only the bytes that differ (EEPROM cells wear out after ~100 000 writes). */
void hal_eeprom_write(uint16_t address, const void* data, uint16_t length);

/** Marks a measured section (a value-iteration sweep) on a spare pin, for the simulator's cycle count. */
void hal_mark(bool active);

/** Waits for the next interrupt (sleep mode idle): the millisecond tick or a received byte. */
void hal_idle(void);

#ifdef __cplusplus
}
#endif
