// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The HAL on the ATmega32 at 16 MHz. With hal_avr_shared.cpp (EEPROM, the
// measurement pin, sleep: the same on the lab board) the only code that knows
// register names and ISRs. Section numbers refer to the ATmega32(L) datasheet,
// Atmel doc2503 (rev. 2503Q-AVR-02/11). Pin map: docs/hardware.md.
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <util/atomic.h>

#include "firmware/hal/byte_ring.h"
#include "firmware/hal/hal.h"

namespace {

// The USART's rings (hal/byte_ring.h): the receive ISR fills rxRing, the main loop fills txRing and the UDRE
// ISR drains it.
ByteRing<64> rxRing;  // 33 ms of line time at 19200 baud: longer than a 10x10 sweep
ByteRing<32> txRing;  // the main loop waits when it is full
volatile uint16_t rxOverruns;

volatile uint32_t millisCount;
volatile int32_t encoderCount;

// Timer1 at prescaler 8 counts 2 MHz: one count is 0.5 us (section "16-bit Timer/Counter1", Table 48).
const uint16_t kTimer1Top = 39999;  // 40 000 counts = 20 ms = 50 Hz servo frame
const uint16_t kCountsPerMicrosecond = 2;

// Switches 1-3 on PA0-PA2 (PORTC's PC2-PC5 are the JTAG pins, enabled by the default fuses).
const uint8_t kDipMask = (1 << PA0) | (1 << PA1) | (1 << PA2);

}  // namespace

// Millisecond tick: Timer2 in CTC mode, 16 MHz / 64 / 250 = 1 kHz. (Timer0 would do on the chip, but simavr 1.6
// models the ATmega32's Timer0 like the ATmega8's, without CTC or a compare interrupt.)
ISR(TIMER2_COMP_vect) {
    millisCount = millisCount + 1;
}

// Encoder channel A on INT0 (PD2), rising edge; channel B on PD3 gives the direction at that edge
// (quadrature: B leads A when the wheel turns forward).
ISR(INT0_vect) {
    if (PIND & (1 << PD3))
        encoderCount = encoderCount + 1;
    else
        encoderCount = encoderCount - 1;
}

ISR(USART_RXC_vect) {
    const uint8_t byte = UDR;  // reading UDR clears RXC (section "USART", "Receive Complete Flag")
    if (!rxRing.push(byte)) rxOverruns = rxOverruns + 1;  // full: the byte is lost, the frame's CRC says so
}

ISR(USART_UDRE_vect) {
    uint8_t byte;
    if (txRing.pop(&byte))
        UDR = byte;
    else
        UCSRB &= ~(1 << UDRIE);  // nothing left: stop the "data register empty" interrupt
}

extern "C" {

void hal_init(void) {
    cli();
    // Servo PWM: Timer1 mode 14, fast PWM with TOP = ICR1 (Table 47), non-inverting outputs on OC1A (PD5) and
    // OC1B (PD4) (Table 45: COM1x1 = 1 clears on compare match, sets at BOTTOM). ICR1 and OCR1x are written
    // before the clock select bits start the counter (simavr, too, only produces PWM in this order).
    DDRD |= (1 << PD4) | (1 << PD5);
    ICR1 = kTimer1Top;
    OCR1A = 1500 * kCountsPerMicrosecond;
    OCR1B = 1500 * kCountsPerMicrosecond;
    TCCR1A = (1 << COM1A1) | (1 << COM1B1) | (1 << WGM11);
    TCCR1B = (1 << WGM13) | (1 << WGM12) | (1 << CS11);  // prescaler 8 (Table 48)

    // Millisecond tick: Timer2 CTC (WGM21, section "8-bit Timer/Counter2", Table 50), prescaler 64 (CS22,
    // Table 54), OCR2 = 249 -> 1 kHz.
    OCR2 = 249;
    TCCR2 = (1 << WGM21) | (1 << CS22);
    TIMSK |= (1 << OCIE2);

    // Encoder: PD2 (INT0) and PD3 inputs with pull-ups; INT0 on the rising edge (ISC01:0 = 3, Table 35).
    DDRD &= ~((1 << PD2) | (1 << PD3));
    PORTD |= (1 << PD2) | (1 << PD3);
    MCUCR |= (1 << ISC01) | (1 << ISC00);
    GICR |= (1 << INT0);

    // DIP switches to ground on PA0-PA2 with the internal pull-ups: a closed switch reads 0.
    DDRA &= ~kDipMask;
    PORTA |= kDipMask;

    // Measurement pin PB0.
    DDRB |= (1 << PB0);
    PORTB &= ~(1 << PB0);

    // USART 19200 8N1: UBRR = 16 MHz / (16 * 19200) - 1 = 51, 0.2 % error (Table 68). UCSRC keeps its reset
    // value 0x86, which is 8N1 (section "USART Register Description"). It shares its I/O address with UBRRH
    // (selected by URSEL, section "Accessing UBRRH/UCSRC Registers"), and simavr 1.6 stores a UCSRC write in
    // UBRRH, which would ruin the baud rate: so it is not written.
    UBRRH = 0;
    UBRRL = 51;
    UCSRB = (1 << RXEN) | (1 << TXEN) | (1 << RXCIE);

    set_sleep_mode(SLEEP_MODE_IDLE);  // idle keeps the timers and the USART running (section "Sleep Modes")
    sei();
}

uint32_t hal_millis(void) {
    uint32_t now;  // four loads, which the tick ISR must not come between
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        now = millisCount;
    }
    return now;
}

void hal_servo_set(uint8_t servo, uint16_t pulse_us) {
    if (pulse_us < HAL_SERVO_MIN_US) pulse_us = HAL_SERVO_MIN_US;
    if (pulse_us > HAL_SERVO_MAX_US) pulse_us = HAL_SERVO_MAX_US;
    const uint16_t counts = pulse_us * kCountsPerMicrosecond;
    // OCR1x are double-buffered in fast PWM (updated at BOTTOM), so a new pulse never cuts one short.
    // The 16-bit write goes through the TEMP register and must not be interrupted (section "Accessing
    // 16-bit Registers"); no ISR here touches Timer1, but be safe.
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        if (servo == HAL_SERVO_ARM)
            OCR1A = counts;
        else
            OCR1B = counts;
    }
}

int32_t hal_encoder_count(void) {
    int32_t count;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        count = encoderCount;
    }
    return count;
}

uint8_t hal_dip_switches(void) {
    return static_cast<uint8_t>(~PINA & kDipMask);  // PA0 -> bit 0, ...: a closed switch reads 0
}

bool hal_uart_read(uint8_t* byte) {
    return rxRing.pop(byte);
}

bool hal_uart_write(uint8_t byte) {
    if (!txRing.push(byte)) return false;
    UCSRB |= (1 << UDRIE);  // (re)start the transmitter interrupt
    return true;
}

uint16_t hal_uart_overruns(void) {
    uint16_t n;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        n = rxOverruns;
    }
    return n;
}

}  // extern "C"
