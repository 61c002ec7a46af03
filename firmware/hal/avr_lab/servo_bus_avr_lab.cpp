// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The lab board's servo bus (firmware/hal/servo_bus.h): USART1 at 1 Mbps, RXD1 = PD2 and TXD1 = PD3 through the
// half-duplex buffer of docs/hardware.md, whose direction pin is PD6 (high: the board drives the bus). Datasheet:
// ATmega164P/324P/644P, Atmel 8011O-AVR-07/10, "USART".
#include <avr/interrupt.h>
#include <avr/io.h>

#include "firmware/hal/byte_ring.h"
#include "firmware/hal/servo_bus.h"

namespace {

const uint8_t kDirection = 1 << PD6;

// Answers are at most 23 bytes (a 17-byte read); a packet out at most HAL_BUS_MAX_PACKET.
ByteRing<32> rxRing;
// Volatile like the ring (hal/byte_ring.h) and for the same reason: the packet's bytes must be stored before the
// volatile stores below that start the UDRE ISR reading them.
volatile uint8_t txBuffer[HAL_BUS_MAX_PACKET];
volatile uint8_t txNext, txLength;
volatile bool sending;

}  // namespace

ISR(USART1_RX_vect) {
    rxRing.push(UDR1);  // false when full: the answer is lost, its exchange times out and is retried
}

ISR(USART1_UDRE_vect) {
    if (txNext == txLength) {
        UCSR1B &= ~(1 << UDRIE1);  // the last byte is in the shift register: TXC1 follows when it has left
        return;
    }
    UDR1 = txBuffer[txNext];
    txNext = txNext + 1;
}

// Transmit complete: the last stop bit is out ("Transmit Complete Flag and Interrupt"), so the line goes back to
// the servos at once. The e-Manual's "Tx, Rx Direction" asks for exactly this, without delay, because the
// servo answers after its Return Delay Time (10 us as the firmware sets it; this ISR takes about 1 us).
ISR(USART1_TX_vect) {
    if (txNext != txLength) return;  // the transmitter ran dry between two bytes: more are coming
    PORTD &= ~kDirection;
    sending = false;
}

void hal_bus_init() {
    PORTD &= ~kDirection;  // receive until there is something to send
    DDRD |= kDirection;
    // 1 Mbps at 16 MHz: UBRR1 = 16 MHz / (16 * 1 Mbps) - 1 = 0 with U2X1 = 0, 0.0 % error (Table 16-12, the
    // fosc = 16 MHz column: 1M is UBRR 0 at normal speed and UBRR 1 in double speed, both 0.0 %, and 1 Mbps is
    // the "Max." of normal speed). Normal speed samples each bit 16 times instead of 8, which gives the receiver
    // the wider error margin ("Asynchronous Operational Range"); the AX-12's own rate is exact at 1 Mbps (its
    // Baud Rate 1: 2 Mbps / (1 + 1), 0.000 %). UCSR1C keeps its reset value 0x06: 8N1, as the servos speak.
    UCSR1A = 0;
    UBRR1H = 0;
    UBRR1L = 0;
    UCSR1B = (1 << RXEN1) | (1 << TXEN1) | (1 << RXCIE1) | (1 << TXCIE1);
}

extern "C" {

bool hal_bus_send(const uint8_t* data, uint8_t length) {
    if (sending || length == 0 || length > HAL_BUS_MAX_PACKET) return false;
    for (uint8_t i = 0; i < length; ++i) txBuffer[i] = data[i];
    txNext = 0;
    txLength = length;
    sending = true;
    PORTD |= kDirection;
    // Writing one clears an old transmit-complete flag. A plain write, not |=: FE1, DOR1 and UPE1 must be written
    // zero ("UCSRnA"), and U2X1 and MPCM1 are zero as hal_bus_init() set them.
    UCSR1A = (1 << TXC1);
    UCSR1B |= (1 << UDRIE1);
    return true;
}

bool hal_bus_sending(void) {
    return sending;
}

bool hal_bus_read(uint8_t* byte) {
    return rxRing.pop(byte);
}

void hal_bus_discard_input(void) {
    rxRing.discard();
}

}  // extern "C"
