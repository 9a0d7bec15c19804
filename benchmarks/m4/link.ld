/* Bare-metal layout of the STM32F405 as QEMU's netduinoplus2 models it:
 * 1 MB flash at 0x08000000 (aliased at 0), 128 KB SRAM at 0x20000000. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1024K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}

ENTRY(benchResetHandler)
_stackTop = ORIGIN(RAM) + LENGTH(RAM);

SECTIONS
{
  .text :
  {
    KEEP(*(.vectors))
    *(.text*)
    *(.rodata*)
    . = ALIGN(4);
  } > FLASH

  .ARM.exidx : { *(.ARM.exidx*) } > FLASH

  .data :
  {
    . = ALIGN(4);
    _dataStart = .;
    *(.data*)
    . = ALIGN(4);
    _dataEnd = .;
  } > RAM AT > FLASH
  _dataLoad = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    _bssStart = .;
    *(.bss*)
    *(COMMON)
    . = ALIGN(4);
    _bssEnd = .;
  } > RAM
}
