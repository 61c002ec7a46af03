// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The byte ring between a UART's interrupt handlers and the main loop, shared
// by the AVR HALs (the prototype's USART, the lab board's radio USART0 and
// servo bus USART1). One side only pushes, the other only pops: the producer
// alone writes head, the consumer alone writes tail, and both are 8-bit, which
// the AVR reads and writes in one instruction, so neither side needs to lock.
//
// What does need care is the order of the stores. The element and the index
// that publishes it are both volatile, and the compiler keeps volatile accesses
// in program order: push() stores the element before head (the other side
// never reads a slot it has not been given), pop() loads the element before
// it stores tail (the producer never overwrites a slot still being read).
// With a plain array and volatile indices, the compiler would be free to sink
// the element store below the index store. Checked in the images' code with
// avr-objdump -d (avr-gcc 5.4, -Os): in push(), inlined into the receive ISR
// and hal_uart_write(), the `st` to the element comes before the `sts` to
// head; in pop(), the `ld` of the element before the `sts` to tail.
//
// A ring is a namespace-scope object: static storage starts it zeroed, which
// is empty, without a constructor the image would have to run.
#include <stdint.h>

template <uint8_t Size>
class ByteRing {
    static_assert(Size >= 2 && Size <= 128 && (Size & (Size - 1)) == 0,
                  "a power of two (the wrap is a mask) that an 8-bit index can hold");
    static const uint8_t kMask = Size - 1;

public:
    /** Producer: appends `byte`; false (nothing stored) when the ring is full. */
    bool push(uint8_t byte) {
        const uint8_t head = head_;
        const uint8_t next = static_cast<uint8_t>((head + 1) & kMask);
        if (next == tail_) return false;
        data_[head] = byte;  // volatile: stays before the index store below
        head_ = next;
        return true;
    }

    /** Consumer: takes the oldest byte; false when the ring is empty. */
    bool pop(uint8_t* byte) {
        const uint8_t tail = tail_;
        if (tail == head_) return false;
        *byte = data_[tail];  // volatile: read before the slot is handed back below
        tail_ = static_cast<uint8_t>((tail + 1) & kMask);
        return true;
    }

    bool empty() const { return head_ == tail_; }

    /** Consumer: drops every byte pushed so far. */
    void discard() { tail_ = head_; }

    /** Bytes a full ring holds: one slot stays free to tell full from empty. */
    static uint8_t capacity() { return kMask; }

private:
    volatile uint8_t data_[Size];
    volatile uint8_t head_;  ///< next slot the producer fills
    volatile uint8_t tail_;  ///< next slot the consumer reads
};
