/*
 * abs_frame.h -- the controller boundary.
 *
 * This is exactly what a separate anti-skid control unit (the paper's
 * TMS320C240 board) sees once per control period: quantized analog inputs,
 * pulse counts from the wheel-speed sensors and 28 VDC discretes in; a valve
 * drive DAC count and annunciation discretes out. The simulator's I/O
 * emulation (src/sim/hwio.c) produces abs_frame_t from plant truth and turns
 * abs_output_t.valve_dac into the RPCS valve command. Every ABS unit (off,
 * ideal, on) sits behind this boundary.
 *
 * Scaling (all integers, the unit sees no physical quantity directly):
 *  - brake_pressure_adc: 10-bit ADC, count c <-> c / 1023 * pressure_full_scale_kpa.
 *    1023 means the transducer is saturated (at or beyond full scale).
 *  - pedal_adc, pedal_b_adc: the two transducers of the brake pedal (SR-21),
 *    each on its own 10-bit ADC with a live zero: released reads
 *    ABS_PEDAL_ZERO_ADC, full travel 1023, demand
 *    (c - ABS_PEDAL_ZERO_ADC) * ABS_PEDAL_DAC_PER_COUNT DAC counts; a count
 *    below ABS_PEDAL_OPEN_ADC is an open circuit or lost excitation (a
 *    broken wire pulls the input to 0), not a released pedal.
 *  - valve_dac: 12-bit DAC, count d <-> commanded brake pressure
 *    d / 4095 * supply_kpa (pressure-control servo valve); 0 = full release.
 *  - wheel_pulses / nose_pulses: sensor pulses (teeth) counted during the
 *    last control period; speed_mps = pulses * 2 pi r / (ppr * period).
 */
#ifndef SKIDPROOF_ABS_FRAME_H
#define SKIDPROOF_ABS_FRAME_H

#include <stdint.h>

#define ABS_ADC_MAX 1023u /* 10-bit ADC full-scale count */
#define ABS_DAC_MAX 4095u /* 12-bit valve-drive DAC full-scale count */

/* Pedal transducer live zero (SR-21). A released pedal reads 20 % of the
 * ADC span, so that 0 (an open wire) is distinguishable from no demand; the
 * 819 counts above it map to the DAC in whole steps of 5 (819 x 5 = 4095). */
#define ABS_PEDAL_ZERO_ADC 204u     /* count of a released pedal */
#define ABS_PEDAL_OPEN_ADC 102u     /* counts below: the channel is open (failed) */
#define ABS_PEDAL_DAC_PER_COUNT 5u  /* DAC counts of demand per pedal count above zero */

/* Static I/O configuration shared by the I/O emulation and the unit. */
typedef struct abs_io_config {
    uint16_t period_us;               /* control period, us */
    uint16_t wheel_pulses_per_rev;    /* braked main-wheel sensor teeth per revolution */
    uint16_t wheel_radius_mm;         /* main-wheel rolling radius, mm */
    uint16_t nose_pulses_per_rev;     /* nose-wheel (reference) sensor teeth per revolution */
    uint16_t nose_radius_mm;          /* nose-wheel rolling radius, mm */
    uint16_t pressure_full_scale_kpa; /* brake-pressure transducer span, kPa (count 1023) */
    uint16_t supply_kpa;              /* hydraulic supply pressure, kPa (pedal 1023, DAC 4095) */
} abs_io_config_t;

/* Inputs sampled at the start of a control period. */
typedef struct abs_frame {
    uint16_t brake_pressure_adc; /* 0..1023, brake-pressure feedback */
    uint16_t pedal_adc;          /* 0..1023, pilot brake demand, transducer A (live zero) */
    uint16_t wheel_pulses;       /* main-wheel pulses in the last period */
    uint16_t nose_pulses;        /* nose-wheel pulses in the last period */
    uint8_t weight_on_wheels;    /* discrete: 1 = main gear on ground */
    uint8_t abs_switch;          /* discrete: 1 = antiskid armed by the crew */
    uint16_t pedal_b_adc;        /* 0..1023, the same pedal's transducer B (SR-21) */
} abs_frame_t;

/* Fault discretes (bit mask in abs_output_t.faults). */
#define ABS_FAULT_WHEEL_SENSOR 0x01u    /* main-wheel count out of range */
#define ABS_FAULT_NOSE_SENSOR 0x02u     /* reference (nose) count out of range / invalid */
#define ABS_FAULT_PRESSURE_SENSOR 0x04u /* pressure ADC saturated or out of range */
#define ABS_FAULT_INPUT_RANGE 0x08u     /* WOW or ABS-switch discrete out of range */
#define ABS_FAULT_WOW 0x10u             /* WOW discrete reads air with both wheels rolling (SR-19), or ground with neither (SR-26) */
#define ABS_FAULT_BRAKE_PRESSURE 0x20u  /* brake pressure disagrees with the command: valve,
                                         * hydraulics or transducer (SR-17) */
#define ABS_FAULT_PEDAL 0x40u           /* a pedal transducer open, or the two disagree (SR-21) */
#define ABS_FAULT_ALL 0x7Fu             /* the core's bits (abs_step) */
#define ABS_FAULT_UNIT 0x80u            /* the executive declared a timing, parameter-memory
                                         * or annunciation-path failure (SR-23..SR-25) */

/* Situation codes written to the trace: 1..10 are the paper's 1E..10E.
 * 0 is used only by units without situation logic (abs=off, abs=ideal). */
#define ABS_SITUATION_NONE 0u

/* Outputs written at the end of a control period. */
typedef struct abs_output {
    uint16_t valve_dac;  /* 0..4095, commanded brake pressure */
    uint8_t situation;   /* 1..10 (1E..10E), or ABS_SITUATION_NONE */
    uint8_t faults;      /* ABS_FAULT_* bits */
    uint8_t antiskid_inop; /* annunciation discrete: 1 = antiskid not protecting */
} abs_output_t;

#endif /* SKIDPROOF_ABS_FRAME_H */
