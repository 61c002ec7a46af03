// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The HAL on the laboratory crawler's board: an ATmega644P at 16 MHz (pin-compatible with the ATmega32, two
// USARTs, 4 KB SRAM, 2 KB EEPROM). With servo_bus_avr_lab.cpp and the prototype's hal/avr/hal_avr_shared.cpp
// (EEPROM, the measurement pin, sleep) the only code of that image that knows register names and ISRs. Sections and tables are those of the ATmega164P/324P/644P datasheet, Atmel 8011O-AVR-07/10.
// Pin map: docs/hardware.md, "The laboratory crawler". What differs from the prototype's HAL (hal/avr/):
// USART1 on PD2/PD3 is the servo bus, so the encoder moves to PB2/PB1 and a pin-change interrupt; the registers
// have the 644P's names (UDR0, TCCR2A, OCR2A, TIMSK2, ...).
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <util/atomic.h>

#include "firmware/hal/byte_ring.h"
#include "firmware/hal/hal.h"

namespace {

// The radio's USART0 rings (hal/byte_ring.h), as on the prototype; the 4 KB leave room for larger ones.
ByteRing<128> rxRing;  // 67 ms of line time at 19200 baud
ByteRing<64> txRing;
volatile uint16_t rxOverruns;

volatile uint32_t millisCount;
volatile int32_t encoderCount;
volatile uint8_t encoderLastA;

// Encoder channel A on PB2 (PCINT10), channel B on PB1: the direction at A's rising edge.
const uint8_t kEncoderA = 1 << PB2, kEncoderB = 1 << PB1;
// Switches 1-3 on PA0-PA2, as on the prototype.
const uint8_t kDipMask = (1 << PA0) | (1 << PA1) | (1 << PA2);

}  // namespace

// Millisecond tick: Timer2 in CTC mode, 16 MHz / 64 / 250 = 1 kHz.
ISR(TIMER2_COMPA_vect) {
    millisCount = millisCount + 1;
}

// A pin change on port B's enabled pins (only PB2, channel A). Counting rising edges of A with B as the
// direction is what the prototype's INT0 does; a pin change interrupt fires on both edges, so the ISR keeps A's
// last level and ignores the falling one. (INT2 would also be free here, but simavr 1.6's mega644 core wires it
// to PB3 instead of PB2, so the simulator could not drive it where the board has it.)
ISR(PCINT1_vect) {
    const uint8_t pins = PINB;
    const uint8_t a = pins & kEncoderA;
    if (a && !encoderLastA) {
        if (pins & kEncoderB)
            encoderCount = encoderCount + 1;
        else
            encoderCount = encoderCount - 1;
    }
    encoderLastA = a;
}

ISR(USART0_RX_vect) {
    const uint8_t byte = UDR0;  // reading UDR0 clears RXC0 ("Receive Complete Flag and Interrupt")
    if (!rxRing.push(byte)) rxOverruns = rxOverruns + 1;  // full: the byte is lost, the frame's CRC says so
}

ISR(USART0_UDRE_vect) {
    uint8_t byte;
    if (txRing.pop(&byte))
        UDR0 = byte;
    else
        UCSR0B &= ~(1 << UDRIE0);  // nothing left: stop the "data register empty" interrupt
}

// The servo bus's USART1 (servo_bus_avr_lab.cpp).
void hal_bus_init();

extern "C" {

void hal_init(void) {
    cli();
    // Millisecond tick: Timer2 CTC (WGM21, "TCCR2A", Waveform Generation Mode table), prescaler 64 (CS22, Table
    // 14-9), OCR2A = 249 -> 1 kHz.
    OCR2A = 249;
    TCCR2A = (1 << WGM21);
    TCCR2B = (1 << CS22);
    TIMSK2 |= (1 << OCIE2A);

    // Encoder: PB2 and PB1 inputs with pull-ups; a pin change interrupt on PB2 only ("External Interrupts":
    // PCMSK1 selects PCINT10, PCICR's PCIE1 enables the PCINT15:8 vector).
    DDRB &= ~(kEncoderA | kEncoderB);
    PORTB |= kEncoderA | kEncoderB;
    encoderLastA = PINB & kEncoderA;
    PCMSK1 |= (1 << PCINT10);
    PCICR |= (1 << PCIE1);

    // DIP switches to ground on PA0-PA2 with the internal pull-ups: a closed switch reads 0.
    DDRA &= ~kDipMask;
    PORTA |= kDipMask;

    // Measurement pin PB0.
    DDRB |= (1 << PB0);
    PORTB &= ~(1 << PB0);

    // The radio on USART0 at 19200 8N1: UBRR0 = 16 MHz / (16 * 19200) - 1 = 51, 0.2 % error (Table 16-12).
    // UCSR0C keeps its reset value 0x06, 8N1 ("UCSRnC"); on the 644P it has an address of its own (no URSEL).
    UBRR0H = 0;
    UBRR0L = 51;
    UCSR0B = (1 << RXEN0) | (1 << TXEN0) | (1 << RXCIE0);

    hal_bus_init();

    set_sleep_mode(SLEEP_MODE_IDLE);  // idle keeps the timers and both USARTs running ("Idle Mode")
    sei();
}

uint32_t hal_millis(void) {
    uint32_t now;  // four loads, which the tick ISR must not come between
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        now = millisCount;
    }
    return now;
}

// The lab board drives its joints over the servo bus; its PWM outlets (PD5, PD4) are not used.
void hal_servo_set(uint8_t, uint16_t) {}

int32_t hal_encoder_count(void) {
    int32_t count;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        count = encoderCount;
    }
    return count;
}

uint8_t hal_dip_switches(void) {
    return static_cast<uint8_t>(~PINA & kDipMask);
}

bool hal_uart_read(uint8_t* byte) {
    return rxRing.pop(byte);
}

bool hal_uart_write(uint8_t byte) {
    if (!txRing.push(byte)) return false;
    UCSR0B |= (1 << UDRIE0);  // (re)start the transmitter interrupt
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
