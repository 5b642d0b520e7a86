/* Linker script for QEMU's mps2-an386 (Arm MPS2 with the AN386 FPGA image, Cortex-M4F).
 *
 * Memory map of the QEMU model (hw/arm/mps2.c, the AN385/AN386 layout):
 *   0x00000000 .. 0x003fffff  ZBT SSRAM1, 4 MiB: the "flash" here (code, vectors, .rodata,
 *                             the load image of .data); VTOR resets to 0, so the vector
 *                             table sits at its start
 *   0x00400000 .. 0x007fffff  mirror of SSRAM1 (not used)
 *   0x01000000 .. 0x01003fff  block RAM, 16 KiB (not used)
 *   0x20000000 .. 0x203fffff  ZBT SSRAM2&3, 4 MiB: the RAM (stack, .data, .bss)
 *   0x21000000 .. 0x21ffffff  PSRAM, 16 MiB (not used)
 * Addresses just below 0x20000000 are unmapped, so a stack overflow faults at once
 * (the stack is the first thing in RAM) instead of corrupting .data.
 *
 * There is deliberately NO heap: no heap section, no `end`/`_end`/`__heap_start` symbol,
 * so anything that pulls in _sbrk (malloc, newlib stdio buffers) fails to link or is
 * caught by the symbol check of scripts/firmware-ci.sh.
 */
ENTRY(Reset_Handler)

/* Stack reserved for the whole program. The budget is 2 KiB (docs/firmware.md); the
 * region is larger so that an overrun is measured by the stack painting, not a crash. */
STACK_SIZE = DEFINED(STACK_SIZE) ? STACK_SIZE : 8K;

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

SECTIONS
{
  .isr_vector : ALIGN(4)
  {
    KEEP(*(.isr_vector))
  } > FLASH

  .text : ALIGN(4)
  {
    *(.text .text.* .gnu.linkonce.t.*)
    *(.glue_7 .glue_7t .vfp11_veneer .v4_bx)
    *(.rodata .rodata.* .gnu.linkonce.r.*)
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    . = ALIGN(4);
  } > FLASH

  /* Present only if something needs exception-table entries (it should not:
   * -fno-exceptions); kept so the size report shows it. */
  .ARM.exidx : ALIGN(4)
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  .stack (NOLOAD) : ALIGN(8)
  {
    __stack_bottom = .;
    . += STACK_SIZE;
    . = ALIGN(8);
    __stack_top = .;
  } > RAM

  .data : ALIGN(4)
  {
    __data_start = .;
    *(.data .data.* .gnu.linkonce.d.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4)
  {
    __bss_start = .;
    *(.bss .bss.* .gnu.linkonce.b.* COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  /DISCARD/ : { *(.note.GNU-stack) *(.gnu_debuglink) *(.ARM.attributes.discard) }
}
